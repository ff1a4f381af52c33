#!/usr/bin/env bash
# ctest replay_estimator: the estimator re-run on a replayed recording gives the recorded states.
#   replay_estimator.sh MAV [FLIGHT_DOMAIN [REPLAY_DOMAIN]]      (REPLAY_KEEP=1 keeps the recordings)
# (a) flies tests/replay/short.yaml (composed, real time) with --record; (b) on a domain of its own starts
# the estimator alone (estimator.yaml) and `mav record` of vehicle_state and status, then `mav replay
# --topics imu,pose --rate 2`; (c) compare_states.py matches the re-run vehicle_state with the recorded
# one by stamp. A re-run whose estimator provably lost imu samples (compare_states.py exit 3: a loaded
# machine descheduled it longer than best effort covers) says nothing about determinism: (b) is repeated,
# at most 3 times; the flight is not.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mav=${1:?usage: replay_estimator.sh MAV [FLIGHT_DOMAIN [REPLAY_DOMAIN]]}
flight_domain=${2:-142}
replay_domain=${3:-143}
attempts=3

fail() { echo "FAIL replay_estimator: $*" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/replay_estimator.XXXXXX")
est_pid=
rec_pid=
cleanup() {
  for pid in $est_pid $rec_pid; do kill -9 "$pid" 2>/dev/null || true; done
  if [ -n "${REPLAY_KEEP:-}" ]; then echo "recordings kept in $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT

echo "== flight on domain $flight_domain, recorded"
"$mav" fly "$here/short.yaml" --record "$tmp/flight.mcap" --domain "$flight_domain" > "$tmp/fly.log" 2>&1 ||
  { tail -20 "$tmp/fly.log"; fail "mav fly failed"; }
tail -8 "$tmp/fly.log"

rerun() {  # ATTEMPT: replays into a fresh estimator, records its output to $tmp/rerun.mcap
  echo "== estimator re-run on domain $replay_domain (attempt $1 of $attempts)"
  "$mav" record "$tmp/rerun.mcap" --domain "$replay_domain" --topics vehicle_state,status > "$tmp/record.log" 2>&1 &
  rec_pid=$!
  "$mav" run "$here/estimator.yaml" --domain "$replay_domain" > "$tmp/estimator.log" 2>&1 &
  est_pid=$!
  # mav replay waits for the estimator's imu and pose readers itself, but nothing shows when the recorder
  # has matched the estimator's vehicle_state writer: Cyclone sometimes discovers a Fast DDS endpoint only
  # about 1 s after its participant (see tests/recorder/run.sh). Give it that, with margin.
  sleep 2
  kill -0 "$est_pid" 2>/dev/null || { cat "$tmp/estimator.log"; fail "the estimator exited at start"; }
  kill -0 "$rec_pid" 2>/dev/null || { cat "$tmp/record.log"; fail "mav record exited at start"; }
  "$mav" replay "$tmp/flight.mcap" --topics imu,pose --rate 2 --domain "$replay_domain" 2>&1 ||
    fail "mav replay failed"
  # The estimator's next heartbeat (2 Hz) carries its counters after the last replayed sample.
  sleep 0.6
  kill -INT "$rec_pid"
  wait "$rec_pid" || { cat "$tmp/record.log"; fail "mav record failed"; }
  rec_pid=
  kill -INT "$est_pid"
  wait "$est_pid" || true  # the estimator reports health, not the test's verdict
  est_pid=
  cat "$tmp/record.log"
}

for attempt in $(seq "$attempts"); do
  rerun "$attempt"
  echo "== re-run vs recorded vehicle_state"
  rc=0
  python3 "$here/compare_states.py" "$tmp/flight.mcap" "$tmp/rerun.mcap" || rc=$?
  [ "$rc" -eq 0 ] && { echo "1 passed, 0 failed"; exit 0; }
  [ "$rc" -eq 3 ] || fail "the re-run states differ from the recorded ones"
done
fail "the re-run estimator lost imu samples in each of $attempts attempts"
