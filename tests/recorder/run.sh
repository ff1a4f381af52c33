#!/usr/bin/env bash
# ctest recorder_end_to_end: `mav record` (Cyclone DDS) records a real-time flight of the stack (Fast DDS)
# and Foxglove's own libraries read the file.
#   run.sh MAV NODE NPM DOMAIN
# (a) installs the pinned npm packages with `npm ci` if node_modules lacks them (fails, does not skip,
#     without the registry), (b) records a short flight with two recorders at once, zstd (the default) and
#     lz4 chunks, and stops them with SIGINT: each file must be complete (summary, indexes), every message
#     must decode with its channel's schema alone, and the derived Foxglove channels must carry the
#     recorded values, and every topic and message path of deploy/foxglove/mavstack-flight.json must resolve
#     in the zstd file (check_layout.mjs), (c) records the flight again (zstd) and kills the recorder with SIGKILL mid-flight:
#     the file must stay readable by the stream reader up to its last chunk.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mav=${1:?usage: run.sh MAV NODE NPM DOMAIN}
node=${2:-node}
npm=${3:-npm}
domain=${4:-98}

fail() { echo "FAIL recorder_end_to_end: $*" >&2; exit 1; }
command -v "$node" >/dev/null 2>&1 || fail "node not found ('$node'): install Node.js >= 18 and re-run cmake"

# shellcheck source=../support/npm_pinned.sh
source "$here/../support/npm_pinned.sh"
ensure_pinned_npm "$here" "$node" "$npm" recorder_end_to_end

tmp=$(mktemp -d "${TMPDIR:-/tmp}/recorder_e2e.XXXXXX")
rec_pid=
rec2_pid=
cleanup() {
  [ -n "$rec_pid" ] && kill -9 "$rec_pid" 2>/dev/null || true
  [ -n "$rec2_pid" ] && kill -9 "$rec2_pid" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
"$mav" topics --json > "$tmp/topics.json"

# Starts the recorder in the background and waits until its participant exists.
start_recorder() {  # FILE LOG [COMPRESSION]
  "$mav" record "$1" --domain "$domain" --compression "${3:-zstd}" > "$2" 2>&1 &
  rec_pid=$!
  for _ in $(seq 100); do
    grep -q "^mav record: recording" "$2" && return 0
    kill -0 "$rec_pid" 2>/dev/null || { cat "$2"; fail "mav record exited at start"; }
    sleep 0.1
  done
  fail "mav record did not start within 10 s"
}
fly() {  # LOG
  "$mav" fly "$here/short_flight.yaml" --domain "$domain" > "$1" 2>&1 || { tail -20 "$1"; fail "mav fly failed"; }
}

# trajectory_request/reply are checked when present but not required: they are volatile events sent within
# about a second of their participants' start, and Cyclone sometimes discovers a Fast DDS endpoint only
# about 1 s after its participant (a lost first SEDP sample, resent a second later). The latched trajectory
# reaches the recorder either way. (`mav fly --record` must wait for Recorder::wait_for_writers instead.)
loop_topics=imu,pose,rotor_speeds,ground_truth,vehicle_state,rate_thrust_command,angular_accel_thrust,rotor_command
failed=0

echo "== clean stop (SIGINT): complete, indexed files, zstd and lz4"
start_recorder "$tmp/clean_lz4.mcap" "$tmp/clean_lz4.log" lz4
rec2_pid=$rec_pid
start_recorder "$tmp/clean.mcap" "$tmp/clean.log"
fly "$tmp/fly1.log"
sleep 0.5
kill -INT "$rec_pid" "$rec2_pid"
rc=0; wait "$rec_pid" || rc=$?
rc2=0; wait "$rec2_pid" || rc2=$?
rec_pid=
rec2_pid=
for c in clean clean_lz4; do cat "$tmp/$c.log"; done
[ "$rc" -eq 0 ] && [ "$rc2" -eq 0 ] || fail "mav record exited with $rc, $rc2 after SIGINT"
for c in zstd lz4; do
  f=$([ "$c" = zstd ] && echo clean || echo clean_lz4)
  total=$(sed -n 's/^total \([0-9]*\) messages.*/\1/p' "$tmp/$f.log")
  [ -n "$total" ] || fail "mav record printed no total"
  "$node" "$here/check_mcap.mjs" "$tmp/$f.mcap" --mode indexed --catalog "$tmp/topics.json" --total "$total" \
    --compression "$c" --scene --expect "$loop_topics,trajectory,status" \
    --seq status:pid,trajectory,trajectory_request,trajectory_reply || { failed=1; tail -12 "$tmp/fly1.log"; }
done

echo "== the shipped Foxglove layout names only what the recording has"
"$node" "$here/check_layout.mjs" "$here/../../deploy/foxglove/mavstack-flight.json" "$tmp/clean.mcap" | grep -v '^PASS' || failed=1

echo "== kill -9 mid-flight: readable up to the last chunk"
start_recorder "$tmp/killed.mcap" "$tmp/killed.log"
fly "$tmp/fly2.log" &
fly_pid=$!
sleep 5
kill -9 "$rec_pid"
wait "$rec_pid" 2>/dev/null || true
rec_pid=
wait "$fly_pid" || fail "mav fly failed during the kill -9 run"
ls -l "$tmp/killed.mcap"
"$node" "$here/check_mcap.mjs" "$tmp/killed.mcap" --mode truncated --compression zstd --expect "$loop_topics" || failed=1

[ "$failed" -eq 0 ] || fail "a check failed (see above)"
echo "recorder_end_to_end: all three recordings pass"
