#!/usr/bin/env bash
# expect.sh CODE TEXT -- COMMAND...: passes iff COMMAND exits with CODE and its stderr contains TEXT
# as one whole line (TEXT ending in "..." : a line starting with the rest); with CODE 2 it must also not have started anything (no "domain N" start-up line).
set -u
code=$1 text=$2
shift 2
[[ $1 == -- ]] && shift
err=$(mktemp)
"$@" >/dev/null 2>"$err"
rc=$?
ok=1
if [[ $rc -ne $code ]]; then echo "exit code $rc, expected $code"; ok=0; fi
if [[ $text == *... ]]; then
  prefix=${text%...}
  found=0
  while IFS= read -r line; do [[ $line == "$prefix"* ]] && found=1; done <"$err"
  ((found)) || { echo "stderr lacks a line starting with: $prefix"; ok=0; }
elif ! grep -qxF -- "$text" "$err"; then
  echo "stderr lacks the line: $text"; ok=0
fi
if [[ $code -eq 2 ]] && grep -q "\] domain [0-9]" "$err"; then echo "components started despite the error"; ok=0; fi
if ((ok == 0)); then echo "--- stderr:"; cat "$err"; fi
rm -f "$err"
((ok == 1))
