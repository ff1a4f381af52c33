#!/usr/bin/env python3
"""How close bare Fast DDS itself comes to five isolated hops: bare five-process rings in every placement.

bare_ring_placements.py [--bin DIR] [--repeat N] [--priority P]

The stack's loop must stay within 1.2x "the bare hops". This measures, on this machine, the
floor any five-process Fast DDS loop has: hop_latency_bench --chain 5 (no component work, nothing else
running) with stage 0 on CPU 0 and stages 1-4 on every combination of CPUs 0 and 1 (16 placements, all at
SCHED_FIFO P), plus one unpinned run at normal scheduling; each as the plain ring and as the control-shaped
ring (the stack's dataflow: stage 3 also reads stages 0 and 1). Each repetition measures an isolated bare hop
(hop_latency_bench, two processes placed by the scheduler) before and after its rings, and divides each
loop's p50 and p99 by five times the mean of the two. Prints Markdown for docs/BENCHMARKS.md. A benchmark:
nothing is asserted; run it on an idle machine, with CAP_SYS_NICE for the FIFO placements.
"""
import argparse
import itertools
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from latency_chain_bench import ROOT, SHAPES, bare_hop, bare_ring  # noqa: E402

DOMAIN = 150  # the bare hop takes 150..153 and the rings 154 on; both under hop_latency_bench's 232


def placements(priority):
    """(label, (cpus, priority) or None) for the unpinned run and the 16 pinned ones."""
    out = [("unpinned, normal scheduling", None)]
    for rest in itertools.product((0, 1), repeat=4):
        cpus = (0,) + rest
        out.append((",".join(map(str, cpus)), (list(cpus), priority)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "build-rel/bin"), help="directory with hop_latency_bench")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--priority", type=int, default=30)
    args = ap.parse_args()
    bench = os.path.join(args.bin, "hop_latency_bench")
    places = placements(args.priority)
    # results[(label, shape)] = [(p50 ratio, p99 ratio, p50 us, p99 us), ...] over repetitions
    results, hops = {}, []
    for rep in range(args.repeat):
        before = bare_hop(bench, DOMAIN)
        loops = {}
        for i, (label, placement) in enumerate(places):
            for j, shape in enumerate(SHAPES):
                loops[(label, shape)] = bare_ring(bench, DOMAIN + 4 + (2 * i + j) % 70, placement, shape)["loop"]
        after = bare_hop(bench, DOMAIN)
        hop = {q: (before[q] + after[q]) / 2 for q in ("p50", "p99")}
        hops.append((before, after))
        for key, loop in loops.items():
            results.setdefault(key, []).append(
                (loop["p50"] / (5 * hop["p50"]), loop["p99"] / (5 * hop["p99"]), loop["p50"], loop["p99"]))
        print(f"repetition {rep + 1} of {args.repeat}: isolated hop p50 {hop['p50']:.1f} us", file=sys.stderr)

    print("Isolated bare hop p50 / p99 (us), before ; after each repetition: " + ", ".join(
        f"{b['p50']:.1f}/{b['p99']:.1f} ; {a['p50']:.1f}/{a['p99']:.1f}" for b, a in hops))
    print()
    print("| placement (CPU of stages 0-4) | shape | loop p50 (us) | loop p99 (us) "
          "| p50 / 5 isolated hops | p99 / 5 isolated hops |")
    print("|---|---|---|---|---|---|")
    median = lambda v: sorted(v)[len(v) // 2]
    span = lambda v, f: f"{median(v):{f}} ({min(v):{f}}-{max(v):{f}})"
    for label, _ in places:
        for shape in SHAPES:
            r = results[(label, shape)]
            print(f"| {label} | {shape} | {span([x[2] for x in r], '.0f')} | {span([x[3] for x in r], '.0f')} "
                  f"| {span([x[0] for x in r], '.2f')}x | {span([x[1] for x in r], '.2f')}x |")
    print()
    for shape in SHAPES:
        best = min((median([x[0] for x in results[(label, shape)]]), label) for label, _ in places)
        under = sum(x[0] <= 1.2 for label, _ in places for x in results[(label, shape)])
        total = sum(len(results[(label, shape)]) for label, _ in places)
        print(f"- {shape}: the best placement by median p50 is {best[1]} at {best[0]:.2f}x of five isolated hops; "
              f"{under} of {total} ring runs are within 1.2x at p50.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
