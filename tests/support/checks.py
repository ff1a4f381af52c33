"""One line per check, then "N passed, M failed" (the line ctest and CI read), for test scripts.

    checks = Checks()
    checks.check(ok, "what was checked")
    return checks.finish()   # prints the totals, 1 on any failure, else 0"""
import math
import os


class Checks:
    def __init__(self):
        self.count, self.failed = 0, 0

    def check(self, ok, text):
        self.count += 1
        self.failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {text}")
        return ok

    def finish(self):
        print(f"{self.count - self.failed} passed, {self.failed} failed")
        return 1 if self.failed else 0

    def phase_bounds(self, report, bounds):
        """Each phase of `mav report --json` within its bounds (flight_options), and complete: a window not on
        the sample grid holds one less than its expected_samples."""
        phases = {p["name"]: p for p in report["phases"]}
        for name, (max_rms, max_max, max_z) in bounds.items():
            p = phases.get(name)
            if p is None:
                self.check(False, f"{name}: no such phase in the recording")
                continue
            complete = p["samples"] >= p["expected_samples"] - 1 and p["samples"] > 100
            self.check(complete and p["rms_m"] < max_rms and p["max_m"] < max_max and p["max_axis_m"][2] < max_z,
                       f"{name}: rms {p['rms_m']:.4f} m (< {max_rms}), max {p['max_m']:.4f} m (< {max_max}), "
                       f"max z {p['max_axis_m'][2]:.4f} m (< {max_z}), {p['samples']} of {p['expected_samples']} samples")


def flight_options(args):
    """The trailing arguments of the flight checkers: an optional "--deploy FILE", then PHASE=RMS[:MAX[:X]]
    bounds (missing ones are infinite). Returns (extra mav fly arguments, {phase: [rms, max, x]})."""
    extra = []
    if args and args[0] == "--deploy":
        extra, args = ["--deploy", args[1]], args[2:]
    bounds = {}
    for spec in args:
        name, values = spec.split("=")
        parts = [float(v) for v in values.split(":")] + [float("inf")] * 2
        bounds[name] = parts[:3]
    return extra, bounds


def tracking_errors(report_dir):
    """[(t, |truth - reference|)] from the tracking.dat of `mav report --out REPORT_DIR`: t, reference (3),
    truth (3), ..., the error truth - reference in columns 14-16."""
    errors = []
    with open(os.path.join(report_dir, "tracking.dat")) as f:
        for line in f:
            v = line.split()
            if len(v) >= 16:
                errors.append((float(v[0]), math.sqrt(sum(float(x) ** 2 for x in v[13:16]))))
    return errors


def numbers(args, defaults):
    """Optional trailing arguments of a checker: args[i] as a float where given, else defaults[i]."""
    return [float(args[i]) if i < len(args) else d for i, d in enumerate(defaults)]
