#!/usr/bin/env python3
"""Runs `mav traj plan REQUEST --json` and checks its output independently of the C++ code:
the coefficients reach every waypoint, rest at the ends, are continuous up to snap at the joints,
respect the limits, and the printed cost equals the integral of the squared o-th derivative (exact
rational integration of the printed coefficients and a composite Simpson rule).
usage: check_traj_json.py MAV REQUEST.yaml
       check_traj_json.py --expect-reject MAV REQUEST.yaml EXPECTED_STDERR_PART"""
import json
import math
import subprocess
import sys
from fractions import Fraction

import yaml

ORDER = {"velocity": 1, "acceleration": 2, "jerk": 3, "snap": 4}
AXES = ["x", "y", "z", "yaw"]


def deriv(c, n):
    for _ in range(n):
        c = [k * c[k] for k in range(1, len(c))]
    return c or [0.0]


def evaluate(c, t):
    acc = 0.0
    for a in reversed(c):
        acc = acc * t + a
    return acc


def scale(c, t):  # rounding scale of evaluating the monomials up to t
    return sum(abs(a) * t ** k for k, a in enumerate(c)) + 1e-300


def exact_cost(c, o, t):
    d = [Fraction(a) for a in deriv(c, o)]
    t = Fraction(t)
    return sum(d[i] * d[j] * t ** (i + j + 1) / (i + j + 1) for i in range(len(d)) for j in range(len(d)))


def simpson_cost(c, o, t, n=2000):
    d = deriv(c, o)
    h = t / n
    s = sum((4 if i % 2 else 2 if 0 < i < n else 1) * evaluate(d, i * h) ** 2 for i in range(n + 1))
    return s * h / 3.0


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def main():
    args = sys.argv[1:]
    if args[0] == "--expect-reject":
        mav, request, expected = args[1:4]
        p = subprocess.run([mav, "traj", "plan", request, "--json"], capture_output=True, text=True)
        if p.returncode != 2 or expected not in p.stderr or p.stdout:
            fail(f"expected exit 2 with '{expected}', got {p.returncode}: {p.stderr!r} {p.stdout!r}")
        print("rejected as expected: " + p.stderr.strip())
        return
    mav, request = args
    p = subprocess.run([mav, "traj", "plan", request, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"exit {p.returncode}: {p.stderr}")
    out = json.loads(p.stdout)  # exactly one JSON object, nothing else
    req = yaml.safe_load(open(request))
    o = ORDER[req.get("optimize", "jerk")]
    if out["optimize"] != req.get("optimize", "jerk") or out["degree"] != req.get("degree", 10):
        fail("optimize/degree not echoed")
    segs = out["segments"]
    wps = req["waypoints"]
    if len(segs) != len(wps) - 1:
        fail("segment count")
    if "segment_times" in req and [s["duration"] for s in segs] != [float(t) for t in req["segment_times"]]:
        fail("durations differ from segment_times")
    tol = 1e-9
    yaw_prev = 0.0
    for k, w in enumerate(wps):
        left = segs[k - 1] if k > 0 else None
        right = segs[k] if k < len(segs) else None
        for ai, axis in enumerate(AXES):
            for d in range(5):
                vals = []
                for s, t in ((left, "end"), (right, "start")):
                    if s is None:
                        continue
                    c = deriv(s["coefficients"][axis], d)
                    at = s["duration"] if t == "end" else 0.0
                    vals.append((evaluate(c, at), scale(c, s["duration"])))
                ref = sum(v[1] for v in vals)
                if len(vals) == 2 and abs(vals[0][0] - vals[1][0]) > tol * ref:
                    fail(f"waypoint {k} {axis}: derivative {d} discontinuous {vals}")
                if d == 0 and ai < 3 and abs(vals[0][0] - w["position"][ai]) > tol * ref + 1e-12:
                    fail(f"waypoint {k} {axis}: position {vals[0][0]} != {w['position'][ai]}")
                given = w.get(["", "velocity", "acceleration", "jerk", "snap"][d]) if d > 0 and ai < 3 else None
                if d > 0 and (k == 0 or k == len(wps) - 1) and given is None and abs(vals[0][0]) > tol * ref + 1e-12:
                    fail(f"waypoint {k} {axis}: not at rest, derivative {d} = {vals[0][0]}")
                if given is not None and abs(vals[0][0] - given[ai]) > tol * ref + 1e-12:
                    fail(f"waypoint {k} {axis}: derivative {d} {vals[0][0]} != given {given[ai]}")
            if axis == "yaw":
                y = vals[0][0] if False else evaluate((left or right)["coefficients"]["yaw"], left["duration"] if left else 0.0)
                target = w.get("yaw", yaw_prev)
                if abs(math.remainder(y - target, 2 * math.pi)) > 1e-9:
                    fail(f"waypoint {k}: yaw {y} is not {target} mod 2 pi")
                if k > 0 and abs(y - yaw_prev) > math.pi + 1e-9:
                    fail(f"waypoint {k}: yaw turned the long way ({yaw_prev} -> {y})")
                yaw_prev = y
    exact = sum(exact_cost(s["coefficients"][a], o, s["duration"]) for s in segs for a in AXES)
    simpson = sum(simpson_cost(s["coefficients"][a], o, s["duration"]) for s in segs for a in AXES)
    if abs(out["cost"] - float(exact)) > 1e-7 * float(exact):
        fail(f"cost {out['cost']} != exact integral {float(exact)}")
    if abs(out["cost"] - simpson) > 1e-6 * simpson:
        fail(f"cost {out['cost']} != Simpson integral {simpson}")
    limits = req.get("limits", {}) if "segment_times" not in req else {}
    for n, name in enumerate(["velocity", "acceleration", "jerk", "snap"], start=1):
        if name not in limits:
            continue
        for s in segs:
            for axis in AXES[:3]:
                c = deriv(s["coefficients"][axis], n)
                peak = max(abs(evaluate(c, s["duration"] * i / 1000)) for i in range(1001))
                if peak > limits[name] * (1 + 1e-9):
                    fail(f"{name} limit {limits[name]} exceeded: {peak}")
    print(f"ok: {len(segs)} segments, cost {out['cost']:.12g} (exact {float(exact):.12g}, Simpson {simpson:.12g})")


if __name__ == "__main__":
    main()
