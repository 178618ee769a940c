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
the instances can tell apart.

Repeated runs: give the results.csv of several runs of the same solvers on the same instances
(e.g. two bench/solve_bench.sh --out folders). An instance's value is then the geometric mean
over its runs (it pairs only when every run on both sides solved it), the cell's count reads
"8x2" (instances x runs per instance), and the bootstrap resamples the runs of each chosen
instance as well, so the interval covers the run-to-run noise too (a search with threads is
timing-dependent: the same configuration run twice differs). A second table then gives each
solver's run-to-run spread: the mean absolute difference of a run's log SoC from its instance's
mean, as a percentage. With one run per instance the table is the single-run one, as before.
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
    """The interval of exp(mean(logs)) for one run per instance (logs: log ratios)."""
    return paired_bootstrap([([x], [0.0]) for x in logs], reps, level, seed)


def log_ratio(mine, ref):
    """log of (geometric mean of mine) / (geometric mean of ref); both are log values."""
    return sum(mine) / len(mine) - sum(ref) / len(ref)


def paired_bootstrap(pairs, reps=10000, level=0.90, seed=0):
    """90% interval of the geometric-mean ratio over instances. pairs: per instance, the log
    values of the solver's runs and of the reference's. Instances are resampled, and so are the
    runs of an instance that has more than one (two-level bootstrap)."""
    if len(pairs) < 2:
        return (float("nan"), float("nan"))
    rng = random.Random(seed)
    n = len(pairs)

    def draw(vals):
        return vals if len(vals) == 1 else [rng.choice(vals) for _ in vals]

    means = []
    for _ in range(reps):
        total = 0.0
        for _ in range(n):
            mine, ref = rng.choice(pairs)
            total += log_ratio(draw(mine), draw(ref))
        means.append(total / n)
    means.sort()
    lo = means[int((1.0 - level) / 2.0 * reps)]
    hi = means[min(reps - 1, int((1.0 + level) / 2.0 * reps))]
    return (math.exp(lo), math.exp(hi))


def run_spread(by_id, metric):
    """Mean absolute deviation of a run's log value from its instance's mean log value, over
    the instances with more than one solved run; None when there are none."""
    devs = []
    for rs in by_id.values():
        vals = [math.log(value(r, metric)) for r in rs if usable(r, metric)]
        if len(vals) < 2:
            continue
        m = sum(vals) / len(vals)
        devs.extend(abs(v - m) for v in vals)
    return sum(devs) / len(devs) if devs else None


def value(row, metric):
    if metric == "soc":
        return float(row["soc"])
    return float(row["first_sum_of_loss"])


def usable(row, metric):
    """A run that solved its instance with a positive value (one a log ratio can use)."""
    return row["solved"] == "1" and value(row, metric) > 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ref", default="lacam-star", help="the reference solver (default lacam-star)")
    ap.add_argument("--metric", choices=["soc", "first"], default="soc",
                    help="soc: final sum of costs (default); first: the first solution's sum_of_loss")
    ap.add_argument("csv", nargs="+", help="solve results.csv files")
    args = ap.parse_args()

    rows = report.read_rows_or_exit(args.csv, "paired.py")
    runs = defaultdict(dict)  # (map, agents) -> solver -> id -> [row, ...] (one per run)
    order = []
    for r in rows:
        if not r.get("id"):
            sys.exit(f"paired.py: {r['_file']}: a row without an instance id (not a solve results.csv?)")
        by_id = runs[(r["map"], int(r["agents"]))].setdefault(r["solver"], {})
        by_id.setdefault(r["id"], []).append(r)
        if r["solver"] not in order:
            order.append(r["solver"])
    if args.ref not in order:
        sys.exit(f"paired.py: no runs of the reference solver '{args.ref}' in the files given")
    others = [s for s in order if s != args.ref]
    what = "final SoC" if args.metric == "soc" else "first solution's sum_of_loss"
    print(f"Paired against {args.ref} ({what}; ratio < 1: shorter plans than {args.ref}'s).")
    print("Cells: instances both solved (x runs per instance when repeated), geometric-mean")
    print("ratio [90% bootstrap interval], better/worse/equal instances, sign-test p.\n")
    print("| map | agents | " + " | ".join(others) + " |")
    print("|---|---|" + "---|" * len(others))
    repeated = False
    for key in sorted(runs):
        ref = runs[key].get(args.ref, {})
        cells = []
        for s in others:
            pairs, counts, better, worse, equal = [], set(), 0, 0, 0
            for iid, rs in runs[key].get(s, {}).items():
                qs = ref.get(iid)
                both = rs + (qs or [])
                if not qs or not all(usable(r, args.metric) for r in both):
                    continue
                mine = [math.log(value(r, args.metric)) for r in rs]
                theirs = [math.log(value(q, args.metric)) for q in qs]
                pairs.append((mine, theirs))
                counts.update((len(mine), len(theirs)))
                d = log_ratio(mine, theirs)
                d = 0.0 if abs(d) < 1e-12 else d  # the same SoC, up to the logs' rounding
                better += d < 0
                worse += d > 0
                equal += d == 0
            if not pairs:
                cells.append("—")
                continue
            gm = math.exp(sum(log_ratio(a, b) for a, b in pairs) / len(pairs))
            lo, hi = paired_bootstrap(pairs)
            interval = f" [{lo:.3f}, {hi:.3f}]" if not math.isnan(lo) else ""
            p = sign_test_p(better, worse)
            n = str(len(pairs))
            lo_k, hi_k = min(counts), max(counts)
            if hi_k > 1:
                repeated = True
                n += f"x{lo_k}" if lo_k == hi_k else f"x{lo_k}-{hi_k}"
            cells.append(f"{n}: {gm:.3f}{interval}, {better}/{worse}/{equal}, p {p:.2f}")
        print(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |")
    if repeated:
        print_spread(runs, order, args.metric)


def print_spread(runs, order, metric):
    """Each solver's run-to-run spread per row (instances with two or more solved runs)."""
    print("\nRun-to-run spread: mean absolute deviation of one run from its instance's mean")
    print("(log SoC, in %), over the instances run more than once.\n")
    print("| map | agents | " + " | ".join(order) + " |")
    print("|---|---|" + "---|" * len(order))
    for key in sorted(runs):
        cells = []
        for s in order:
            sp = run_spread(runs[key].get(s, {}), metric)
            cells.append("—" if sp is None else f"{100 * sp:.1f}%")
        print(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
