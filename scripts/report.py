#!/usr/bin/env python3
"""Evaluation report from solve's results.csv files (docs/solve.md).

    scripts/report.py OUT_DIR [--csv A.csv B.csv ...] [--index EVAL/index.csv --solve BIN/solve]

Reads OUT_DIR/**/results.csv (or the given files), and writes
OUT_DIR/report.md with, per map and agent count and solver: success rate, mean
SoC/LB with a 95% confidence interval (over solved instances), first-solution
and total runtime, first vs final quality; an ablation table as in the paper;
and plots in OUT_DIR/plots/ (SVG): SoC/LB vs agents per solver, runtime vs
agents, first vs final quality. With --index and --solve, one solution per map
(lagat's, else the first solver's, at the largest agent count solved) is
rendered by `solve render` into OUT_DIR/renders/<map>.svg. OUT_DIR/report.html
beside report.md holds the same tables with every plot and render inlined: one
self-contained file that opens offline.
"""
import argparse
import csv
import glob
import html
import math
import os
import subprocess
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


def read_rows_or_exit(files, prog):
    """read_rows for a command-line tool: a bad or missing file ends it with one line
    naming the file (and line) and exit status 1."""
    try:
        return read_rows(files)
    except BadInput as e:
        sys.exit(f"{prog}: {e}")
    except OSError as e:
        sys.exit(f"{prog}: {e.filename}: {e.strerror}")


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


def pick_solution(rows, mp):
    """The run to render for map mp: lagat's (else the first solver's) solved run
    with the most agents, first id; None when nothing was solved."""
    solved = [r for r in rows if r["map"] == mp and r["solved"] == "1"]
    if not solved:
        return None
    solvers = sorted({r["solver"] for r in solved})
    prefer = "lagat" if "lagat" in solvers else solvers[0]
    runs = [r for r in solved if r["solver"] == prefer]
    return sorted(runs, key=lambda r: (-int(r["agents"]), r["id"]))[0]


def renders(rows, index_path, solve_bin, out_dir):
    """One SVG per map (solve render); [(map, path, caption)]. Failures are reported, not fatal."""
    with open(index_path, newline="") as fh:
        index = {r["id"]: r for r in csv.DictReader(fh)}
    base = os.path.dirname(os.path.abspath(index_path))
    made = []
    os.makedirs(os.path.join(out_dir, "renders"), exist_ok=True)
    for mp in sorted({r["map"] for r in rows}):
        r = pick_solution(rows, mp)
        if r is None or r["id"] not in index:
            continue
        result = os.path.join(os.path.dirname(r["_file"]), "results", r["solver"], r["id"] + ".txt")
        row = index[r["id"]]
        out = os.path.join(out_dir, "renders", mp + ".svg")
        cmd = [solve_bin, "render", "-m", os.path.join(base, row["map"]), "-i", os.path.join(base, row["scen"]),
               result, "-o", out]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0 or not os.path.exists(out):
            print(f"report: could not render {result}: {(p.stderr or p.stdout).strip()}", file=sys.stderr)
            continue
        made.append((mp, out, f"{mp}: {r['solver']}, {r['agents']} agents, {r['id']}, SoC {r['soc']} "
                              f"(LB {r['soc_lb']})"))
    return made


def md_table_html(md):
    """Our markdown pipe tables as an HTML table."""
    lines = [l for l in md.strip().split("\n") if l.startswith("|")]
    cells = [[c.strip() for c in l.strip("|").split("|")] for l in lines]
    head, body = cells[0], cells[2:]
    out = ["<table><tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in head) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in body]
    return "\n".join(out) + "</table>"


def inline_svg(path):
    with open(path) as fh:
        text = fh.read()
    start = text.find("<svg")
    return text[start:] if start >= 0 else ""


def write_html(path, intro, sections, plots_made, renders_made):
    parts = ["<!DOCTYPE html>", "<html><head><meta charset=\"utf-8\"><title>lagat evaluation report</title>",
             "<style>body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;"
             "margin:1em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
             "figure{display:inline-block;margin:1em}svg{max-width:100%;height:auto}</style></head><body>",
             "<h1>lagat evaluation report</h1>", f"<p>{html.escape(intro)}</p>"]
    for title, md in sections:
        parts += [f"<h2>{html.escape(title)}</h2>", md_table_html(md)]
    if renders_made:
        parts.append("<h2>Solutions (click one to pause it)</h2>")
        parts += [f"<figure>{inline_svg(p)}<figcaption>{html.escape(c)}</figcaption></figure>"
                  for _, p, c in renders_made]
    if plots_made:
        parts.append("<h2>Plots</h2>")
        parts += [f"<figure>{inline_svg(p)}</figure>" for p in plots_made]
    parts.append("</body></html>")
    with open(path + ".tmp", "w") as fh:
        fh.write("\n".join(parts) + "\n")
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir")
    ap.add_argument("--csv", nargs="*", help="results.csv files (default: OUT_DIR/**/results*.csv)")
    ap.add_argument("--index", help="the eval index.csv the results ran over (for --solve)")
    ap.add_argument("--solve", help="the solve binary: render one solution per map (needs --index)")
    a = ap.parse_args()
    if bool(a.index) != bool(a.solve):
        sys.exit("report: --index and --solve go together")
    # the merged table of a job array, not also its shard tables
    files = a.csv or sorted(f for f in glob.glob(os.path.join(a.out_dir, "**", "results*.csv"), recursive=True)
                            if ".shard-" not in os.path.basename(f) or
                            not os.path.exists(os.path.join(os.path.dirname(f), "results.csv")))
    if not files:
        sys.exit(f"report: no results.csv under {a.out_dir}")
    rows = read_rows_or_exit(files, "report")
    if not rows:
        sys.exit("report: the results files hold no rows")
    stats = summarise(rows)
    made = plots(stats, a.out_dir)
    rendered = renders(rows, a.index, a.solve, a.out_dir) if a.solve else []
    intro = (f"{len(rows)} runs from {len(files)} results file(s). SoC/LB: mean over solved "
             "instances with a 95% t-interval; loss = sum_of_loss (lacam3's objective); "
             "runtimes are means in ms.")
    sections = [("Per map, agent count and solver", table(stats)),
                ("Ablations (per map and agent count)", ablation_table(stats))]
    with open(os.path.join(a.out_dir, "report.md.tmp"), "w") as f:
        f.write("# lagat evaluation report\n\n" + intro + "\n\n")
        f.write(f"## {sections[0][0]}\n\n" + sections[0][1] + "\n\n")
        f.write(f"## {sections[1][0]}\n\n" + sections[1][1] + "\n\n")
        f.write("n/a: that variant was not run (e.g. no pre-trained-only or scratch model given).\n\n")
        if rendered:
            f.write("## Solutions\n\n" + "\n\n".join(
                f"![{c}](renders/{os.path.basename(p)})" for _, p, c in rendered) + "\n\n")
        if made:
            f.write("## Plots\n\n" + "\n".join(f"![{os.path.basename(p)}](plots/{os.path.basename(p)})"
                                               for p in made) + "\n")
    os.replace(os.path.join(a.out_dir, "report.md.tmp"), os.path.join(a.out_dir, "report.md"))
    write_html(os.path.join(a.out_dir, "report.html"), intro, sections, made, rendered)
    print(f"report: wrote {os.path.join(a.out_dir, 'report.md')}, report.html, {len(made)} plots and "
          f"{len(rendered)} rendered solution(s)")


if __name__ == "__main__":
    main()
