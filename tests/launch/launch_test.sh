#!/usr/bin/env bash
# mav launch: clean run, a process that fails to start, restart on failure, signal forwarding, --host,
# config errors before anything starts. Domain ids 81-85, every wait bounded.
set -u
mav=$1
here=$(cd "$(dirname "$0")" && pwd)
deploy=$(cd "$here/../../deploy/deployments" && pwd)
pass=0 fail=0
check() {  # check NAME CONDITION-RESULT(0/1) DETAIL
  if [[ $2 -eq 0 ]]; then pass=$((pass + 1)); echo "ok: $1"; else fail=$((fail + 1)); echo "FAIL: $1"; echo "$3"; fi
}
log=$(mktemp)

# 1. The demo deployment runs to completion, the late process after the first one reported.
timeout 90 "$mav" launch "$deploy/demo_multi_process.yaml" --domain 81 >"$log" 2>&1
rc=$?
grep -qE "total imu: [0-9.]+ Hz, [1-9][0-9]+ received" "$log"
check "demo deployment exits 0 with data delivered" $(( rc != 0 || $? != 0 )) "$(cat "$log")"

# 2. A process that fails at start-up stops the deployment; the error names it and its components.
timeout 60 "$mav" launch "$here/deploy_broken.yaml" --domain 82 >"$log" 2>&1
rc=$?
grep -qF "mav launch: process 'broken' [mon (latency_monitor)] exited with status 1" "$log"
check "failed start named, exit non-zero, others stopped" $(( rc == 0 || $? != 0 )) "$(cat "$log")"

# 3. Restart on failure after kill -9, then SIGTERM forwarded: every process ends, exit 0.
timeout 60 "$mav" launch "$here/deploy_restart.yaml" --domain 83 >"$log" 2>&1 &
launcher=$!
victim=""
for _ in $(seq 100); do
  victim=$(pgrep -f "mav run $here/long_monitor.yaml" | head -1)
  [[ -n $victim ]] && break
  sleep 0.1
done
sleep 1
[[ -n $victim ]] && kill -9 "$victim"
for _ in $(seq 100); do grep -q "restart 1 of 2" "$log" && break; sleep 0.1; done
sleep 1
kill -TERM "$launcher"
wait "$launcher"
rc=$?
restarted=$(grep -c "restart 1 of 2" "$log")
left=$(pgrep -fc "mav run $here/long_monitor.yaml")
check "killed process restarted, SIGTERM stops all cleanly" $(( rc != 0 || restarted != 1 || left != 0 )) "rc=$rc restarted=$restarted left=$left
$(cat "$log")"

# 4. --host starts only that host's processes.
timeout 30 "$mav" launch "$here/deploy_hosts.yaml" --host vehicle --domain 84 >"$log" 2>&1 &
launcher=$!
for _ in $(seq 100); do grep -q "domain 84, 1 component" "$log" && break; sleep 0.1; done
sleep 0.5
kill -TERM "$launcher"
wait "$launcher"
grep -qF "hosts: 1 process(es)" "$log" && ! grep -q "long_monitor" "$log"
check "--host vehicle starts only demo_monitor" $? "$(cat "$log")"

# 5. A config error inside a referenced process file: exit 2, file:line:col named, nothing started.
timeout 30 "$mav" launch "$here/deploy_bad_config.yaml" --domain 85 >"$log" 2>&1
rc=$?
grep -qE "nan_rate.yaml:7:16: components\[0\].config.rate_hz: expected a finite number, got .nan" "$log" && ! grep -q "process(es) on domain" "$log"
check "config error reported before start, exit 2" $(( rc != 2 || $? != 0 )) "$(cat "$log")"

rm -f "$log"
echo "$pass passed, $fail failed"
((fail == 0))
