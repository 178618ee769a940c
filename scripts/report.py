#!/usr/bin/env python3
"""Evaluation report from solve's results.csv files (docs/solve.md).

    scripts/report.py OUT_DIR [--csv A.csv B.csv ...]

Reads OUT_DIR/**/results.csv (or the given files), and writes
OUT_DIR/report.md with, per map and agent count and solver: success rate, mean
SoC/LB with a 95% confidence interval (over solved instances), first-solution
and total runtime, first vs final quality; an ablation table as in the paper;
and plots in OUT_DIR/plots/ (SVG): SoC/LB vs agents per solver, runtime vs
agents, first vs final quality.
"""
import argparse
import csv
import glob
import math
import os
import sys
from collections import defaultdict

# Ablation rows (paper, Table "ablations"): label -> solver name in results.csv.
ABLATIONS = [
    ("LaGAT (full)", "lagat"),
    ("− fine-tuning", "lagat-no-finetune"),
    ("− pre-training", "lagat-no-pretrain"),
    ("− guidance (LaCAM*, lacam3-class)", "lacam-star"),
    ("− deadlock detection", "lagat-no-dd"),
    ("− search (MAGAT* + CS-PIBT)", "cspibt"),
]

T95 = {1: 12.71, 2: 4.30, 3: 3.18, 4: 2.78, 5: 2.57, 6: 2.45, 7: 2.36, 8: 2.31, 9: 2.26, 10: 2.23,
       15: 2.13, 20: 2.09, 30: 2.04}


def t95(df):
    if df <= 0:
        return float("nan")
    keys = sorted(T95)
    for k in keys:
        if df <= k:
            return T95[k]
    return 1.96


def mean_ci(xs):
    if not xs:
        return float("nan"), float("nan")
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    var = sum((x - m) ** 2 for x in xs) / (len(xs) - 1)
    return m, t95(len(xs) - 1) * math.sqrt(var / len(xs))


REQUIRED = ["map", "agents", "solver", "solved", "soc", "soc_lb", "sum_of_loss", "first_ms",
            "first_sum_of_loss", "final_ms"]
INT_FIELDS = ["agents", "soc", "soc_lb", "sum_of_loss"]
FLOAT_FIELDS = ["first_ms", "first_sum_of_loss", "final_ms"]


class BadInput(Exception):
    pass


def read_rows(files):
    """Rows of solve's results.csv files; BadInput names the file, line and problem."""
    rows = []
    for f in files:
        with open(f, newline="") as fh:
            reader = csv.DictReader(fh)
            missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
            if missing:
                raise BadInput(f"{f}:1: missing column(s) {', '.join(missing)} (not a solve results.csv?)")
            for r in reader:
                where = f"{f}:{reader.line_num}"
                if None in r or any(r[c] is None for c in REQUIRED):
                    raise BadInput(f"{where}: wrong number of fields")
                if r["solved"] not in ("0", "1"):
                    raise BadInput(f"{where}: solved must be 0 or 1, got '{r['solved']}'")
                for c in INT_FIELDS + FLOAT_FIELDS:
                    try:
                        (int if c in INT_FIELDS else float)(r[c])
                    except ValueError:
                        raise BadInput(f"{where}: {c} is not a number: '{r[c]}'") from None
                if int(r["agents"]) <= 0:
                    raise BadInput(f"{where}: agents must be positive, got {r['agents']}")
                r["_file"] = f
                rows.append(r)
    return rows


def summarise(rows):
    """(map, agents, solver) -> statistics."""
    groups = defaultdict(list)
    for r in rows:
        groups[(r["map"], int(r["agents"]), r["solver"])].append(r)
    out = {}
    for key, rs in groups.items():
        solved = [r for r in rs if r["solved"] == "1"]
        ratio = [int(r["soc"]) / max(1, int(r["soc_lb"])) for r in solved]
        first = [float(r["first_sum_of_loss"]) / max(1, int(r["soc_lb"])) for r in solved
                 if float(r["first_sum_of_loss"]) >= 0]
        final_loss = [int(r["sum_of_loss"]) / max(1, int(r["soc_lb"])) for r in solved]
        first_ms = [float(r["first_ms"]) for r in solved if float(r["first_ms"]) >= 0]
        final_ms = [float(r["final_ms"]) for r in rs]
        m, ci = mean_ci(ratio)
        out[key] = {
            "n": len(rs), "solved": len(solved), "success": len(solved) / len(rs),
            "soc_lb": m, "soc_lb_ci": ci,
            "first_loss_lb": mean_ci(first)[0], "final_loss_lb": mean_ci(final_loss)[0],
            "first_ms": mean_ci(first_ms)[0], "final_ms": mean_ci(final_ms)[0],
        }
    return out


def fmt(x, d=2):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def table(stats):
    lines = ["| map | agents | solver | success | SoC/LB (95% CI) | first loss/LB | final loss/LB | "
             "first solution ms | run ms |", "|---|---|---|---|---|---|---|---|---|"]
    for (mp, n, s) in sorted(stats):
        st = stats[(mp, n, s)]
        ci = "" if math.isnan(st["soc_lb_ci"]) else f" ± {st['soc_lb_ci']:.2f}"
        lines.append(f"| {mp} | {n} | {s} | {st['solved']}/{st['n']} | {fmt(st['soc_lb'])}{ci} | "
                     f"{fmt(st['first_loss_lb'])} | {fmt(st['final_loss_lb'])} | {fmt(st['first_ms'], 0)} | "
                     f"{fmt(st['final_ms'], 0)} |")
    return "\n".join(lines)


def ablation_table(stats):
    # One column pair per map and agent count: pooling agent counts would average
    # each variant over a different set of solved instances (a variant that solves
    # only the easy rows would look best).
    rows = sorted({(k[0], k[1]) for k in stats})
    solvers = {k[2] for k in stats}
    lines = ["| variant | " + " | ".join(f"{m} {a} success | {m} {a} SoC/LB" for m, a in rows) + " |",
             "|---|" + "---|---|" * len(rows)]
    for label, solver in ABLATIONS:
        cells = []
        for mp, agents in rows:
            r = stats.get((mp, agents, solver))
            if solver not in solvers or r is None:
                cells += ["n/a", "n/a"]
                continue
            cells += [f"{r['solved']}/{r['n']}", fmt(r["soc_lb"]) if r["solved"] > 0 else "—"]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plots(stats, out_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report: matplotlib missing (scripts/install-deps.sh installs python3-matplotlib); no plots",
              file=sys.stderr)
        return []
    os.makedirs(os.path.join(out_dir, "plots"), exist_ok=True)
    maps = sorted({k[0] for k in stats})
    solvers = sorted({k[2] for k in stats})
    made = []
    for metric, ylabel, fname in [("soc_lb", "SoC / LB", "soc_lb"),
                                  ("first_ms", "first solution [ms]", "runtime"),
                                  ("success", "success rate", "success")]:
        fig, axes = plt.subplots(1, len(maps), figsize=(4.5 * len(maps), 3.6), squeeze=False)
        for ax, mp in zip(axes[0], maps):
            for s in solvers:
                pts = sorted((k[1], v[metric]) for k, v in stats.items() if k[0] == mp and k[2] == s)
                pts = [(a, b) for a, b in pts if not math.isnan(b)]
                if pts:
                    ax.plot([a for a, _ in pts], [b for _, b in pts], marker="o", label=s)
            ax.set_title(mp)
            ax.set_xlabel("agents")
            ax.set_ylabel(ylabel)
            if metric == "first_ms":
                ax.set_yscale("log")
            ax.grid(alpha=0.3)
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(out_dir, "plots", fname + ".svg")
        fig.savefig(path)
        plt.close(fig)
        made.append(path)
    # First vs final quality (sum_of_loss / LB), one point per map, agents and solver.
    fig, ax = plt.subplots(figsize=(4.8, 4.2))
    for s in solvers:
        pts = [(v["first_loss_lb"], v["final_loss_lb"]) for k, v in stats.items() if k[2] == s]
        pts = [p for p in pts if not (math.isnan(p[0]) or math.isnan(p[1]))]
        if pts:
            ax.scatter([a for a, _ in pts], [b for _, b in pts], label=s, s=18)
    lim = ax.get_xlim()
    ax.plot(lim, lim, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("first solution: sum_of_loss / LB")
    ax.set_ylabel("final: sum_of_loss / LB")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(out_dir, "plots", "first_vs_final.svg")
    fig.savefig(path)
    plt.close(fig)
    made.append(path)
    return made


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir")
    ap.add_argument("--csv", nargs="*", help="results.csv files (default: OUT_DIR/**/results*.csv)")
    a = ap.parse_args()
    files = a.csv or sorted(glob.glob(os.path.join(a.out_dir, "**", "results*.csv"), recursive=True))
    if not files:
        sys.exit(f"report: no results.csv under {a.out_dir}")
    try:
        rows = read_rows(files)
    except (BadInput, OSError) as e:
        sys.exit(f"report: {e}")
    if not rows:
        sys.exit("report: the results files hold no rows")
    stats = summarise(rows)
    made = plots(stats, a.out_dir)
    with open(os.path.join(a.out_dir, "report.md.tmp"), "w") as f:
        f.write("# lagat evaluation report\n\n")
        f.write(f"{len(rows)} runs from {len(files)} results file(s). SoC/LB: mean over solved "
                "instances with a 95% t-interval; loss = sum_of_loss (lacam3's objective); "
                "runtimes are means in ms.\n\n")
        f.write("## Per map, agent count and solver\n\n" + table(stats) + "\n\n")
        f.write("## Ablations (per map and agent count)\n\n" + ablation_table(stats) + "\n\n")
        f.write("n/a: that variant was not run (e.g. no pre-trained-only or scratch model given).\n\n")
        if made:
            f.write("## Plots\n\n" + "\n".join(f"![{os.path.basename(p)}](plots/{os.path.basename(p)})"
                                               for p in made) + "\n")
    os.replace(os.path.join(a.out_dir, "report.md.tmp"), os.path.join(a.out_dir, "report.md"))
    print(f"report: wrote {os.path.join(a.out_dir, 'report.md')} and {len(made)} plots")


if __name__ == "__main__":
    main()
