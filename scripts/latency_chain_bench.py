#!/usr/bin/env python3
"""The closed loop's latency per hop and end to end against bare Fast DDS hops, measured in one run.

latency_chain_bench.py [--bin DIR] [--scenario FILE] [--out DIR] [--repeat N]

In this order, on this machine: a bare Fast DDS hop (hop_latency_bench) and a bare Fast DDS ring of five
processes shaped like the chain (hop_latency_bench --chain 5) and one shaped like the stack's dataflow
(--shape control: the rate loop's stage also reads the plant's and the estimator's topics), each once with
normal scheduling and once pinned and prioritized as each of deploy/deployments/sim_multi_process_fifo.yaml
and sim_multi_process_fifo_1cpu.yaml places the chain's processes; then the serial-chain scenario
(deploy/scenarios/latency_serial.yaml: plant IMU -> estimator -> controller -> rate loop -> allocator -> plant
at 1 kHz on the wall clock) in each deployment, recorded, then each once more without the recorder (an
observer that costs the chain a UDP send per sample); then the bare hop and the rings again. Per hop and end
to end (p50/p99/max) from `mav report --json`; each DDS hop's reception latency and the loop back into the
plant from the processes' own measurements (their log lines); the stack's CPU per simulated second from
`mav fly`.
Prints a Markdown report for docs/BENCHMARKS.md. Nothing here is asserted: it is a benchmark, run on an
idle machine.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEPLOYMENTS = ["sim_multi_process", "sim_multi_process_fifo", "sim_multi_process_fifo_1cpu", "sim_composed", "sim_composed_fifo"]
CHAIN_HOPS = 4  # imu -> vehicle_state -> rate_thrust_command -> angular_accel_thrust -> rotor_command
# The ring's stages in the chain's order: the process file each deployment entry names -> stage.
RING_STAGES = {"plant": 0, "estimator": 1, "position_controller": 2, "rate_controller": 3, "allocator": 4}
# Which ring each multi-process deployment is compared with (composed has no hop to compare).
RING_OF = {"sim_multi_process": "normal", "sim_multi_process_fifo": "rt", "sim_multi_process_fifo_1cpu": "rt1"}
# The chain's DDS hops as the receiving process logs them when it stops (runtime's reception latency line):
# the reader's reception time minus the writer's publish time, measured with or without a recorder.
RECEPTIONS = [("estimator", "mavstack/imu"), ("position_controller", "mavstack/vehicle_state"),
              ("rate_controller", "mavstack/rate_thrust_command"), ("allocator", "mavstack/angular_accel_thrust"),
              ("plant", "mavstack/rotor_command")]


def ring_placement(deployment):
    """(cpus per stage, priority) of the chain's processes in a deployment file, for hop_latency_bench --chain."""
    with open(os.path.join(ROOT, "deploy/deployments", deployment + ".yaml")) as f:
        entries = yaml.safe_load(f)["processes"]
    cpus, priorities = [None] * len(RING_STAGES), set()
    for e in entries:
        stem = os.path.splitext(os.path.basename(e["file"]))[0]
        stage = next((i for k, i in RING_STAGES.items() if stem == k or stem.startswith(k + "_")), None)
        if stage is None:
            continue
        if len(e.get("cpus", [])) != 1:
            raise RuntimeError(f"{deployment}: {stem} is not pinned to one CPU")
        cpus[stage] = e["cpus"][0]
        priorities.add(e.get("realtime_priority", 0))
    if None in cpus or len(priorities) != 1:
        raise RuntimeError(f"{deployment}: the chain's five processes need one CPU each and one priority")
    return cpus, priorities.pop()


def bare_ring(bench, domain, placement=None, shape="ring"):
    """The bare ring's latency up to stage 4 (like end to end) and back to stage 0 (like the loop). Shape
    "control": the stack's dataflow, where stage 3 (the rate loop) also reads stages 0 and 1."""
    cmd = [bench, "--chain", "5", "--count", "3000", "--domain-base", str(domain), "--shape", shape]
    if placement:
        cmd += ["--cpus", ",".join(map(str, placement[0])), "--priority", str(placement[1])]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=True).stdout
    rows = {}
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) >= 8 and cells[0] in ("relay", "ring"):
            rows[cells[1]] = {"p50": float(cells[4]), "p99": float(cells[6]), "max": float(cells[7])}
    if "4" not in rows or "0 (back)" not in rows:
        raise RuntimeError("no ring rows in hop_latency_bench --chain output:\n" + out)
    return {"e2e": rows["4"], "loop": rows["0 (back)"]}


SHAPES = ["ring", "control"]


def rings(bench, domain, placements):
    """Per RING_OF entry a bare ring and a control-shaped one, placed like its deployment (None: normal
    scheduling, unpinned): {(name, shape): ...}; domains domain .. domain + 2 * len(placements) - 1."""
    keys = [(name, shape) for name in placements for shape in SHAPES]
    return {k: bare_ring(bench, domain + i, placements[k[0]], k[1]) for i, k in enumerate(keys)}


def receptions(stderr):
    """{(process, topic): {p50, p99, max, count}} from the processes' reception latency log lines."""
    out = {}
    for m in re.finditer(r"\[(\w+)\] reception latency p50/p99/max us \(samples\): (.*)", stderr):
        for cell in re.finditer(r"(\S+) ([\d.]+)/([\d.]+)/([\d.]+) \((\d+)\)", m.group(2)):
            out[(m.group(1), cell.group(1))] = {"p50": float(cell.group(2)), "p99": float(cell.group(3)),
                                                "max": float(cell.group(4)), "count": int(cell.group(5))}
    return out


def mean_ring(a, b):
    return {k: {q: (a[k][q] + b[k][q]) / 2 for q in ("p50", "p99", "max")} for k in a}


def bare_hop(bench, domain_base):
    out = subprocess.run([bench, "--rounds", "2", "--count", "3000", "--domain-base", str(domain_base)],
                         capture_output=True, text=True, timeout=300, check=True).stdout
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) >= 8 and cells[0] == "bare" and cells[1] == "pooled":
            return {"p50": float(cells[4]), "p99": float(cells[6]), "max": float(cells[7])}
    raise RuntimeError("no pooled bare row in hop_latency_bench output:\n" + out)


def fly(mav, scenario, deployment, domain, out_dir, record):
    """One flight; with `record`, per hop from the recording, else only the plant's loop and the CPU."""
    path = os.path.join(out_dir, deployment + ".mcap")
    run = subprocess.run([mav, "fly", scenario, "--deploy", os.path.join(ROOT, "deploy/deployments", deployment + ".yaml"),
                          "--domain", str(domain)] + (["--record", path] if record else []),
                         capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        raise RuntimeError(f"mav fly ({deployment}) exited {run.returncode}:\n{run.stderr[-3000:]}")
    loop = re.search(r"loop latency .* over (\d+) samples: p50 ([\d.]+) us, p99 ([\d.]+) us, max ([\d.]+) us", run.stderr)
    cpu = re.search(r"stack CPU .*: ([\d.]+) ms per simulated second", run.stderr)
    fifo = "] SCHED_FIFO priority" in run.stderr and "cannot run at SCHED_FIFO" not in run.stderr
    hops = {}
    if record:
        report = subprocess.run([mav, "report", path, "--json"], capture_output=True, text=True, timeout=300, check=True)
        hops = {h["hop"]: h for h in json.loads(report.stdout)["latency_us"]}
    return {
        "hops": hops,
        "loop": {"count": int(loop.group(1)), "p50": float(loop.group(2)), "p99": float(loop.group(3)),
                 "max": float(loop.group(4))} if loop else None,
        "receptions": receptions(run.stderr),
        "cpu_ms": float(cpu.group(1)) if cpu else float("nan"),
        "fifo": fifo,
    }


def measure(mav, bench, scenario, out_dir):
    """One repetition: bare hop and rings, every deployment recorded then unrecorded, bare hop and rings again."""
    placements = {name: None if name == "normal" else ring_placement(d) for d, name in RING_OF.items()}
    before, rings_before = bare_hop(bench, 210), rings(bench, 220, placements)  # 220-225
    flights = {d: fly(mav, scenario, d, 200 + i, out_dir, True) for i, d in enumerate(DEPLOYMENTS)}
    unrecorded = {d: fly(mav, scenario, d, 200 + i, out_dir, False) for i, d in enumerate(DEPLOYMENTS)}
    after, rings_after = bare_hop(bench, 214), rings(bench, 226, placements)  # 226-231
    bare = {k: (before[k] + after[k]) / 2 for k in ("p50", "p99", "max")}
    ring = {name: mean_ring(rings_before[name], rings_after[name]) for name in rings_before}
    return before, after, bare, flights, unrecorded, ring


def ratios(bare, flights, unrecorded, ring, d):
    """Each (p50, p99) or None: against the bare ring scheduled like the deployment (end to end, loop,
    unrecorded loop), against the control-shaped one (the two loops), then against n isolated bare hops
    (end to end and the two loops)."""
    e2e = flights[d]["hops"].get("end_to_end")
    loops = [flights[d]["loop"], unrecorded[d]["loop"]]
    r, rc = ring.get((RING_OF.get(d), "ring")), ring.get((RING_OF.get(d), "control"))
    div = lambda a, b: (a["p50"] / b["p50"], a["p99"] / b["p99"]) if a and b else None
    hops = lambda n: {"p50": n * bare["p50"], "p99": n * bare["p99"]}
    out = [div(e2e, r and r["e2e"])] + [div(loop, r and r["loop"]) for loop in loops]
    out += [div(loop, rc and rc["loop"]) for loop in loops]
    out += [div(e2e, hops(CHAIN_HOPS))] + [div(loop, hops(CHAIN_HOPS + 1)) for loop in loops]
    return out


RATIO_LABELS = ["end to end / bare ring to stage 4", "loop / bare ring", "without the recorder: loop / bare ring",
                "loop / bare control-shaped ring", "without the recorder: loop / bare control-shaped ring",
                "end to end / 4 isolated bare hops", "loop / 5 isolated bare hops",
                "without the recorder: loop / 5 isolated bare hops"]


def print_table(before, after, bare, flights, unrecorded, ring):
    fmt = lambda h: f"{h['p50']:.1f} / {h['p99']:.1f} / {h['max']:.0f}"
    rt = lambda r: f"{r[0]:.2f}x ; {r[1]:.2f}x" if r else "-"
    names = list(flights)
    print("| hop (p50 / p99 / max, us) | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for hop in next(iter(flights.values()))["hops"]:
        print(f"| {hop} | " + " | ".join(fmt(flights[d]["hops"][hop]) for d in names) + " |")
    print("| loop imu -> plant (plant's measurement) | " +
          " | ".join(fmt(flights[d]["loop"]) if flights[d]["loop"] else "-" for d in names) + " |")
    print("| without the recorder: loop imu -> plant | " +
          " | ".join(fmt(unrecorded[d]["loop"]) if unrecorded[d]["loop"] else "-" for d in names) + " |")
    for process, topic in RECEPTIONS:
        for label, runs in (("", flights), ("without the recorder: ", unrecorded)):
            print(f"| {label}DDS hop {topic.split('/')[-1]} -> {process} (reception) | " + " | ".join(
                fmt(runs[d]["receptions"][(process, topic)]) if (process, topic) in runs[d]["receptions"] else "-"
                for d in names) + " |")
    print("| without the recorder: sum of the 5 DDS hops' p50 / loop p50 (the rest: the components' work) | " +
          " | ".join(f"{sum(unrecorded[d]['receptions'][k]['p50'] for k in RECEPTIONS):.0f} / "
                     f"{unrecorded[d]['loop']['p50']:.0f}"
                     if unrecorded[d]["loop"] and all(k in unrecorded[d]["receptions"] for k in RECEPTIONS) else "-"
                     for d in names) + " |")
    print(f"| bare Fast DDS hop (before {before['p50']:.1f} / {before['p99']:.1f}, after {after['p50']:.1f} / "
          f"{after['p99']:.1f}; mean) | {bare['p50']:.1f} / {bare['p99']:.1f} | |")
    for shape, what in (("ring", "bare ring"), ("control", "bare control-shaped ring (stage 3 also reads 0 and 1)")):
        for part, label in (("e2e", "to stage 4"), ("loop", "back to stage 0")):
            print(f"| {what} {label}, scheduled like the deployment (mean of before and after) | " +
                  " | ".join(fmt(ring[(RING_OF[d], shape)][part]) if d in RING_OF else "-" for d in names) + " |")
        print(f"| {what} back to stage 0 / 5 isolated bare hops (p50 ; p99) | " + " | ".join(
            f"{ring[(RING_OF[d], shape)]['loop']['p50'] / (5 * bare['p50']):.2f}x ; "
            f"{ring[(RING_OF[d], shape)]['loop']['p99'] / (5 * bare['p99']):.2f}x" if d in RING_OF else "-"
            for d in names) + " |")
    r = {d: ratios(bare, flights, unrecorded, ring, d) for d in names}
    for i, label in enumerate(RATIO_LABELS):
        print(f"| {label} (p50 ; p99) | " + " | ".join(rt(r[d][i]) for d in names) + " |")
    print("| stack CPU per simulated second, recorded / not (ms) | " + " | ".join(
        f"{flights[d]['cpu_ms']:.0f} / {unrecorded[d]['cpu_ms']:.0f}" for d in names) + " |")
    print("| SCHED_FIFO in effect | " + " | ".join("yes" if flights[d]["fifo"] else "no" for d in names) + " |")
    print()
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "build-rel/bin"), help="directory with mav and hop_latency_bench")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "deploy/scenarios/latency_serial.yaml"))
    ap.add_argument("--out", default="/tmp/latency_chain_bench")
    ap.add_argument("--repeat", type=int, default=3, help="repetitions; the summary gives each ratio's median")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    mav, bench = os.path.join(args.bin, "mav"), os.path.join(args.bin, "hop_latency_bench")

    all_ratios = []
    for k in range(args.repeat):
        print(f"### Repetition {k + 1} of {args.repeat}\n")
        all_ratios.append(print_table(*measure(mav, bench, args.scenario, args.out)))
    median = lambda v: sorted(v)[len(v) // 2]
    labels = RATIO_LABELS
    print(f"### Median over {args.repeat} repetitions (p50 ; p99)\n")
    print("| ratio | " + " | ".join(DEPLOYMENTS) + " |")
    print("|---|" + "---|" * len(DEPLOYMENTS))
    for i, label in enumerate(labels):
        cells = []
        for d in DEPLOYMENTS:
            values = [r[d][i] for r in all_ratios if r[d][i]]
            cells.append(f"{median([v[0] for v in values]):.2f}x ; {median([v[1] for v in values]):.2f}x"
                         f" (p50 {min(v[0] for v in values):.2f}-{max(v[0] for v in values):.2f},"
                         f" p99 {min(v[1] for v in values):.2f}-{max(v[1] for v in values):.2f})" if values else "-")
        print(f"| {label} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
