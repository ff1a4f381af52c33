#!/usr/bin/env bash
# ctest foxglove_idl_decode: Foxglove's OMG IDL parser and CDR reader read what Fast DDS writes.
#   run.sh FIXTURES_BINARY NODE NPM
# (a) writes the fixtures (IDL, CDR, expected JSON) into a temporary directory, (b) installs the pinned
# @foxglove packages with `npm ci` if node_modules lacks them (needs the npm registry once; fails, does not
# skip, without it), (c) checks them with check_foxglove.mjs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
fixtures=${1:?usage: run.sh FIXTURES_BINARY NODE NPM}
node=${2:-node}
npm=${3:-npm}

fail() { echo "FAIL foxglove_idl_decode: $*" >&2; exit 1; }
command -v "$node" >/dev/null 2>&1 || fail "node not found ('$node'): install Node.js >= 18 (e.g. apt-get install nodejs npm) and re-run cmake"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/foxglove_fixtures.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$fixtures" "$tmp" || fail "$fixtures failed"

# shellcheck source=../support/npm_pinned.sh
source "$here/../support/npm_pinned.sh"
ensure_pinned_npm "$here" "$node" "$npm" foxglove_idl_decode

"$node" "$here/check_foxglove.mjs" "$tmp"
