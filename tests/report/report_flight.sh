#!/usr/bin/env bash
# `mav report` on a recorded flight: the plots, index.html and per-phase RMS against `mav fly --json` of the
# same flight (check_report.py); without gnuplot it still writes JSON and HTML and exits 3; a missing or
# non-MCAP file exits 2 naming the file; a truncated recording is still analysed.
# report_flight.sh MAV SOURCE_DIR DOMAIN
set -u
mav=$1
src=$2
domain=$3
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
pass() { echo "ok   $*"; passed=$((passed + 1)); }
fail() { echo "FAIL $*"; failed=$((failed + 1)); }
finish() { echo "$passed passed, $failed failed"; ((failed == 0)); exit; }

# Up to three flights: one whose every phase lost too many samples to compare with mav fly is flown again.
for attempt in 1 2 3; do
  "$mav" fly "$here/short.yaml" --deploy "$src/deploy/deployments/sim_composed.yaml" --domain "$domain" \
    --record "$tmp/flight.mcap" --json >"$tmp/fly.json" 2>"$tmp/fly.err"
  rc=$?
  if ((rc != 0)); then tail -20 "$tmp/fly.err"; fail "mav fly exited with $rc"; finish; fi
  rm -rf "$tmp/report"
  "$mav" report "$tmp/flight.mcap" --json --out "$tmp/report" >"$tmp/report.json" 2>"$tmp/report.err"
  rc=$?
  cat "$tmp/report.err"
  python3 "$here/check_report.py" "$tmp/fly.json" "$tmp/report.json" "$tmp/report"
  check=$?
  ((check == 2)) && echo "flight $attempt: no phase comparable with mav fly, flying again" && continue
  break
done
if ((rc == 0)); then pass "mav report exited 0"; else fail "mav report exited with $rc"; fi
if ((check == 0)); then pass "report agrees with mav fly"; else fail "report checks (check_report.py exit $check)"; fi

# Without gnuplot on PATH: JSON and HTML all the same, a warning naming gnuplot, exit 3.
mkdir "$tmp/empty_path"
PATH="$tmp/empty_path" "$mav" report "$tmp/flight.mcap" --out "$tmp/no_gnuplot" >/dev/null 2>"$tmp/no_gnuplot.err"
rc=$?
if ((rc == 3)) && grep -q "gnuplot" "$tmp/no_gnuplot.err" && [[ -s $tmp/no_gnuplot/report.json && -s $tmp/no_gnuplot/index.html ]] &&
  grep -q '"plots": \[\]' "$tmp/no_gnuplot/report.json"; then
  pass "without gnuplot: exit 3, warning, JSON and HTML"
else
  fail "without gnuplot: exit $rc, $(cat "$tmp/no_gnuplot.err")"
fi

# Unreadable input: exit 2 and the file's name.
for bad in "$tmp/no_such_file.mcap" "$here/short.yaml"; do
  "$mav" report "$bad" --out "$tmp/bad" >/dev/null 2>"$tmp/bad.err"
  rc=$?
  if ((rc == 2)) && grep -qF "$bad" "$tmp/bad.err"; then pass "$(basename "$bad"): exit 2 naming it"; else fail "$bad: exit $rc: $(cat "$tmp/bad.err")"; fi
done

# A recording cut in the middle (as by kill -9) is analysed up to the cut.
size=$(stat -c %s "$tmp/flight.mcap")
head -c $((size / 2)) "$tmp/flight.mcap" >"$tmp/cut.mcap"
"$mav" report "$tmp/cut.mcap" --json --out "$tmp/cut_report" >"$tmp/cut.json" 2>"$tmp/cut.err"
rc=$?
if ((rc == 0)) && python3 -c '
import json, sys
cut, full = (json.load(open(f)) for f in sys.argv[1:3])
n_cut, n_full = cut["overall"]["truth_samples"], full["overall"]["truth_samples"]
print(f"cut: {cut['"'"'messages'"'"']} of {full['"'"'messages'"'"']} messages, {n_cut} of {n_full} truth samples in phases")
sys.exit(0 if 0 < n_cut < n_full else 1)' "$tmp/cut.json" "$tmp/report.json"; then
  pass "truncated recording analysed up to the cut"
else
  fail "truncated recording: exit $rc: $(tail -3 "$tmp/cut.err")"
fi
finish
