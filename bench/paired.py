#!/usr/bin/env python3
"""Paired comparison of solve runs on the same instances (docs/solve.md, "Benchmark").

    bench/paired.py [--ref lacam-star] [--metric soc|first] RESULTS.csv ...

Reads solve's results.csv files (any number, e.g. every OUT/runs/*/*/results.csv of
bench/solve_bench.sh), pairs the runs of each solver with the reference solver's runs on the
same instance id, and prints per map and agent count: the instances both solved, the geometric
mean of the per-instance ratio solver / reference (below 1: the solver's plans are shorter),
a 90% bootstrap interval of that mean (10,000 resamples of the instances, fixed seed), the
instances where the solver is better / worse / equal, and the two-sided sign-test p-value.
With few instances per row the spread between instances is as large as most differences
between solvers; pairing removes the instance's own difficulty, and the interval says what
the instances can tell apart (it does not cover run-to-run noise of one instance).
"""
import argparse
import math
import os
import random
import sys
from collections import defaultdict

# solve's results.csv reader, with its checks, is scripts/report.py's.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import report  # noqa: E402


def sign_test_p(wins, losses):
    """Two-sided exact binomial test of wins against losses (ties dropped)."""
    n = wins + losses
    if n == 0:
        return 1.0
    k = min(wins, losses)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0**n
    return min(1.0, 2.0 * tail)


def bootstrap_interval(logs, reps=10000, level=0.90, seed=0):
    if len(logs) < 2:
        return (float("nan"), float("nan"))
    rng = random.Random(seed)
    n = len(logs)
    means = sorted(sum(rng.choice(logs) for _ in range(n)) / n for _ in range(reps))
    lo = means[int((1.0 - level) / 2.0 * reps)]
    hi = means[min(reps - 1, int((1.0 + level) / 2.0 * reps))]
    return (math.exp(lo), math.exp(hi))


def value(row, metric):
    if metric == "soc":
        return float(row["soc"])
    return float(row["first_sum_of_loss"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ref", default="lacam-star", help="the reference solver (default lacam-star)")
    ap.add_argument("--metric", choices=["soc", "first"], default="soc",
                    help="soc: final sum of costs (default); first: the first solution's sum_of_loss")
    ap.add_argument("csv", nargs="+", help="solve results.csv files")
    args = ap.parse_args()

    rows = report.read_rows_or_exit(args.csv, "paired.py")
    runs = defaultdict(dict)  # (map, agents) -> solver -> id -> row
    order = []
    for r in rows:
        if not r.get("id"):
            sys.exit(f"paired.py: {r['_file']}: a row without an instance id (not a solve results.csv?)")
        runs[(r["map"], int(r["agents"]))].setdefault(r["solver"], {})[r["id"]] = r
        if r["solver"] not in order:
            order.append(r["solver"])
    if args.ref not in order:
        sys.exit(f"paired.py: no runs of the reference solver '{args.ref}' in the files given")
    others = [s for s in order if s != args.ref]
    what = "final SoC" if args.metric == "soc" else "first solution's sum_of_loss"
    print(f"Paired against {args.ref} ({what}; ratio < 1: shorter plans than {args.ref}'s).")
    print("Cells: instances both solved, geometric-mean ratio [90% bootstrap interval],")
    print("better/worse/equal instances, sign-test p.\n")
    print("| map | agents | " + " | ".join(others) + " |")
    print("|---|---|" + "---|" * len(others))
    for key in sorted(runs):
        ref = runs[key].get(args.ref, {})
        cells = []
        for s in others:
            mine = runs[key].get(s, {})
            logs, better, worse, equal = [], 0, 0, 0
            for iid, r in mine.items():
                q = ref.get(iid)
                if q is None or r["solved"] != "1" or q["solved"] != "1":
                    continue
                a, b = value(r, args.metric), value(q, args.metric)
                if a <= 0 or b <= 0:
                    continue
                logs.append(math.log(a / b))
                better += a < b
                worse += a > b
                equal += a == b
            if not logs:
                cells.append("—")
                continue
            gm = math.exp(sum(logs) / len(logs))
            lo, hi = bootstrap_interval(logs)
            interval = f" [{lo:.3f}, {hi:.3f}]" if not math.isnan(lo) else ""
            p = sign_test_p(better, worse)
            cells.append(f"{len(logs)}: {gm:.3f}{interval}, {better}/{worse}/{equal}, p {p:.2f}")
        print(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
