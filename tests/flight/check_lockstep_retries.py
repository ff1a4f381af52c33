#!/usr/bin/env python3
"""Flies one lockstep scenario once per number of lockstep retries and checks that every flight completes
without a lockstep timeout and that they are the same flight: the retries only change how often a lost
sample is asked for again, never what the stack answers (every per-phase RMS and maximum equal).

check_lockstep_retries.py MAV SCENARIO DEPLOY DOMAIN RETRIES..."""
import json
import re
import subprocess
import sys


def main():
    mav, scenario, deploy, domain = sys.argv[1:5]
    retries = [int(r) for r in sys.argv[5:]]
    flights, failed = {}, 0
    for i, r in enumerate(retries):
        run = subprocess.run([mav, "fly", scenario, "--deploy", deploy, "--domain", str(int(domain) + i), "--json",
                              "--lockstep", f"{{retries: {r}}}"], capture_output=True, text=True, timeout=600)
        result = json.loads(run.stdout) if run.stdout.strip().startswith("{") else {}
        timeouts = re.findall(r"\[plant\] stopped at .* (\d+) lockstep timeouts", run.stderr)
        ok = run.returncode == 0 and result.get("completed") and timeouts and timeouts[-1] == "0"
        print(f"{'ok  ' if ok else 'FAIL'} retries {r}: exit {run.returncode}, completed {result.get('completed')}, "
              f"lockstep timeouts {timeouts[-1] if timeouts else 'not logged'}, " +
              ", ".join(f"{p['name']} rms {p['rms_m']:.6f} max {p['max_m']:.6f}" for p in result.get("phases", [])))
        if not ok:
            print(run.stderr[-3000:])
        failed += not ok
        flights[r] = result.get("phases", [])
    first = flights[retries[0]]
    for r in retries[1:]:
        same = [(p["name"], p["rms_m"], p["max_m"]) for p in flights[r]] == [(p["name"], p["rms_m"], p["max_m"]) for p in first]
        print(f"{'ok  ' if same else 'FAIL'} retries {r} flies the same flight as retries {retries[0]}")
        failed += not same
    checks = 2 * len(retries) - 1
    print(f"{checks - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
