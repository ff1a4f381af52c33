#!/usr/bin/env python3
"""Flies tests/flight/windy_hover.yaml (its `sim:` sets a 2 m/s wind) with a recording and checks that the
override reached the plant: every recorded ground-truth sample carries wind_W = [2, 0, 0] (gusts off),
and that the stack still holds the paper's hover bound in that wind.

check_overrides.py MAV SCENARIO DOMAIN OUT.mcap"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
import mcap_messages  # noqa: E402

# GroundTruth after its StampHeader (3 x uint64): p_W, v_W, a_W (3 doubles each), q_WB (4), w_B (3), wind_W (3).
WIND_OFFSET = 24 + 8 * (3 + 3 + 3 + 4 + 3)


def main():
    mav, scenario, domain, out = sys.argv[1:5]
    run = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", out],
                         capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        print(run.stderr[-4000:])
        print(f"FAIL: mav fly exited with {run.returncode}")
        return 1
    phases = {p["name"]: p for p in json.loads(run.stdout)["phases"]}
    winds = [mcap_messages.doubles(d, WIND_OFFSET, 3) for t, _, _, d in mcap_messages.messages(out)
             if t == "mavstack/ground_truth"]
    failed = 0
    wrong = [w for w in winds if max(abs(w[0] - 2.0), abs(w[1]), abs(w[2])) > 1e-12]
    ok = len(winds) > 5000 and not wrong
    print(f"{'ok  ' if ok else 'FAIL'} wind in {len(winds)} ground-truth samples: {len(wrong)} differ from [2, 0, 0]"
          f"{' e.g. ' + str(wrong[0]) if wrong else ''}")
    failed += not ok
    hover = phases.get("hover", {})
    ok = hover.get("samples", 0) > 4000 and hover["rms_m"] < 0.022 and hover["max_m"] < 0.061
    print(f"{'ok  ' if ok else 'FAIL'} hover in 2 m/s wind: rms {hover.get('rms_m')} m (< 0.022), "
          f"max {hover.get('max_m')} m (< 0.061), {hover.get('samples')} samples")
    failed += not ok
    print(f"{2 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
