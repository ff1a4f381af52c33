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

# Installed packages must be the pinned ones (package.json devDependencies, exact versions).
installed_ok() {
  "$node" -e '
    const fs = require("fs"), path = require("path");
    const dir = process.argv[1];
    const want = JSON.parse(fs.readFileSync(path.join(dir, "package.json"), "utf8")).devDependencies;
    for (const [name, version] of Object.entries(want)) {
      const p = path.join(dir, "node_modules", name, "package.json");
      if (!fs.existsSync(p) || JSON.parse(fs.readFileSync(p, "utf8")).version !== version) process.exit(1);
    }' "$here"
}
if ! installed_ok; then
  echo "foxglove_idl_decode: installing the pinned @foxglove packages: npm ci in $here"
  command -v "$npm" >/dev/null 2>&1 || fail "npm not found ('$npm') and $here/node_modules lacks the pinned packages"
  (cd "$here" && "$npm" ci --no-audit --no-fund) ||
    fail "'npm ci' failed in $here (no access to the npm registry?). Run it once with network access; node_modules/ is reused afterwards."
  installed_ok || fail "npm ci did not install the versions pinned in $here/package.json"
fi

"$node" "$here/check_foxglove.mjs" "$tmp"
