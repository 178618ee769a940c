#!/usr/bin/env python3
"""The tables of bench/solve_bench.sh (docs/solve.md, "Benchmark").

    bench/bench_table.py [--time 30] RESULTS.csv ...

Reads solve's results.csv files (with scripts/report.py's reader and its checks) and prints,
per map and agent count: each solver's solved/runs, mean final SoC/LB, mean first-solution ms
and first sum-of-loss/LB; then where each solver's time goes (from the result.txt files beside
each results.csv: OUT/results/SOLVER/ID.txt); then lagat against lacam-star when both ran.
"""
import argparse
import os
import sys
from collections import defaultdict

# solve's results.csv reader, with its checks, is scripts/report.py's.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import report  # noqa: E402


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def group(rows):
    """(map, agents) -> rows, and the solvers in the order they first appear."""
    g, order = defaultdict(list), []
    for r in rows:
        g[(r["map"], int(r["agents"]))].append(r)
        if r["solver"] not in order:
            order.append(r["solver"])
    return g, order


def result_fields(r):
    """The key=value fields of the run's result.txt (solution lines left out); {} when absent."""
    if not r.get("id"):
        return {}
    path = os.path.join(os.path.dirname(r["_file"]), "results", r["solver"], r["id"] + ".txt")
    out = {}
    if os.path.exists(path):
        with open(path) as fh:
            for line in fh:
                k, _, v = line.partition("=")
                if k not in ("starts", "goals", "solution"):
                    out[k] = v.strip()
    return out


def quality_table(limit, g, order):
    """Prints the main table; returns (map, agents, solver) -> (solved, mean final SoC/LB)."""
    print(f"solve_bench: {limit} s per run. Cells: solved/runs, mean final SoC/LB over the solved runs,")
    print("mean first-solution ms and the first solution's sum-of-loss/LB (lacam3's cost_initial_solution);")
    print("bold: the row's best final SoC/LB among the solvers that solved the most.\n")
    print("| map | agents | " + " | ".join(order) + " |")
    print("|---|---|" + "---|" * len(order))
    best = {}
    for key in sorted(g):
        cells = []
        for s in order:
            rs = [r for r in g[key] if r["solver"] == s]
            ok = [r for r in rs if r["solved"] == "1"]
            q = [int(r["soc"]) / max(1, int(r["soc_lb"])) for r in ok]
            t = [float(r["first_ms"]) for r in ok]
            f = [float(r["first_sum_of_loss"]) / max(1, int(r["soc_lb"])) for r in ok]
            best[(key, s)] = (len(ok), mean(q))
            cells.append((len(ok), len(rs), mean(q), mean(t), mean(f)))
        most = max(c[0] for c in cells)
        top = min((round(c[2], 3) for c in cells if c[0] == most and c[0] > 0), default=None)
        text = []
        for ok, n, q, t, f in cells:
            if n == 0:
                text.append("not run")
            elif ok == 0:
                text.append(f"0/{n}, —")
            else:
                fmt = "**{:.3f}**" if ok == most and round(q, 3) == top else "{:.3f}"
                text.append(f"{ok}/{n}, " + fmt.format(q) + f", {t:.0f} ms / {f:.2f}")
        print(f"| {key[0]} | {key[1]} | " + " | ".join(text) + " |")
    return best


def time_table(g, order):
    """Where a solver's time goes (result.txt fields, mean per solved run)."""
    print("\nWhere the time goes (mean per solved run): high-level nodes, in all and when the first")
    print("solution was found (— for runs older than that field); model calls and ms per call")
    print("(observations + inference); first solutions that were the unguided rival's; agents released")
    print("by deadlock detection per 100 agent-nodes; agents the confidence gate left on cost-to-go per")
    print("100 guided agent-decisions.\n")
    print("| map | agents | solver | nodes | nodes at first | model calls | ms/call | rival first | DD per 100 | gated per 100 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key in sorted(g):
        for s in order:
            rs = [result_fields(r) for r in g[key] if r["solver"] == s and r["solved"] == "1"]
            rs = [x for x in rs if x]
            if not rs:
                continue

            def num(k):
                return mean([float(x.get(k, 0)) for x in rs])

            nodes = num("num_high_level_node")
            first = f"{num('num_high_level_node_initial'):.0f}" if "num_high_level_node_initial" in rs[0] else "—"
            if "model_calls" not in rs[0]:
                print(f"| {key[0]} | {key[1]} | {s} | {nodes:.0f} | {first} | — | — | — | — | — |")
                continue
            calls = num("model_calls")
            ms = num("model_inference_ms") + num("model_featurise_ms")
            per_call = f"{ms / calls:.1f}" if calls > 0 else "—"
            rival = sum(x.get("first_solution_from") == "unguided" for x in rs)
            dd = 100 * num("deadlock_agents_marked") / max(1.0, nodes * key[1])
            gated = 100 * num("agents_deferred") / max(1.0, calls * key[1])
            print(f"| {key[0]} | {key[1]} | {s} | {nodes:.0f} | {first} | {calls:.0f} | {per_call} | "
                  f"{rival}/{len(rs)} | {dd:.2f} | {gated:.1f} |")


def verdicts(g, order, best):
    if "lagat" not in order or "lacam-star" not in order:
        return
    print("\nlagat against lacam-star (final SoC/LB; success):")
    for key in sorted(g):
        (ns, qs), (ne, qe) = best[(key, "lagat")], best[(key, "lacam-star")]
        verdict = "better" if ns >= ne and qs < qe else "not better"
        print(f"- {key[0]} {key[1]}: {qs:.3f} vs {qe:.3f}, {ns} vs {ne} solved: {verdict}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time", default="?", help="the runs' time limit in s (for the heading)")
    ap.add_argument("results", nargs="+", help="solve results.csv files")
    args = ap.parse_args()
    rows = report.read_rows_or_exit(args.results, "bench_table.py")
    g, order = group(rows)
    best = quality_table(args.time, g, order)
    time_table(g, order)
    verdicts(g, order, best)


if __name__ == "__main__":
    main()
