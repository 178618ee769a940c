#!/usr/bin/env python3
"""Side-by-side benchmark of lagat's solvers against public MAPF solvers built from source.

Builds lacam3 (Kei18/lacam3), MAPF-LNS2's `lns` (Jiaoyang-Li/MAPF-LNS2) and TACKLE's `tackle`
(thomyphan/counterfactual-mapf-lns) from source folders the user names, runs them beside
`expert` and `solve --mode lagat` on the same instances, converts the peers' path files into
lacam3 result.txt files, checks every plan with `solve check` and prints one table per time
limit: success, mean final SoC/LB, median first-solution ms, peak RSS (MB).

Every run is one folder under OUT/runs/<solver>/<limit>s/<row>/<instance>[-seedS]/ (result.txt +
run.json); `--seeds K` runs every solver K times per instance (seeds 0..K-1); a run
whose run.json exists is not run again, so a second call resumes, and `--fresh expert` re-measures
our runs only while the peers' rows are kept (their binaries do not change).
See docs/peers.md for how to get the sources and what each column means.
"""
import argparse
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# GNU time (Debian's `time`) measures a run's peak RSS from a small parent: a child forked
# from this Python process starts with its resident set, which wait4's ru_maxrss keeps
# through exec (a floor of 15-33 MB under every run, as measured beside docs/peers.md).
GNU_TIME = "/usr/bin/time" if os.access("/usr/bin/time", os.X_OK) else None
PAPER_MAPS = ["dense-warehouse", "dense-room", "dense-maze"]
PAPER_AGENTS = [64, 96, 128]
# MovingAI rows: (map, scenario, agents), files under SHARED/maps/movingai.
MOVINGAI_ROWS = [
    ("random-32-32-20", "random-32-32-20-random-1.scen", 300),
    ("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-even-10.scen", 450),
    ("room-32-32-4", "room-32-32-4-even-10.scen", 130),
    ("maze-32-32-2", "maze-32-32-2-even-1.scen", 100),
    ("den520d", "den520d-even-1.scen", 800),
    ("ost003d", "ost003d-even-1.scen", 800),
]
# Rows also run at the short and long limits.
SHORT_LONG_ROWS = {"dense-warehouse-128", "dense-room-128", "dense-maze-128", "random-32-32-20-300"}
PEERS = ["lacam3", "lns", "tackle"]
OURS = ["expert", "lagat"]


def log(msg):
    print(f"peers: {msg}", file=sys.stderr, flush=True)


def fail(msg):
    print(f"peers: error: {msg}", file=sys.stderr)
    sys.exit(2)


# ---------------------------------------------------------------- building the peers
def build_peer(name, src, build_root):
    """cmake-builds a peer's source folder out of tree; returns its binary."""
    src = Path(src).resolve()
    if not (src / "CMakeLists.txt").is_file():
        fail(f"{name}: {src} has no CMakeLists.txt (see docs/peers.md for how to get the sources)")
    if name == "lacam3" and not (src / "third_party/argparse/CMakeLists.txt").is_file():
        fail(f"lacam3: {src}/third_party/argparse is empty: lacam3 needs its argparse submodule "
             "(git submodule update --init, docs/peers.md)")
    binary_name = {"lacam3": "main", "lns": "lns", "tackle": "tackle"}[name]
    bdir = build_root / name
    binary = bdir / binary_name
    if binary.is_file():
        return binary
    log(f"building {name} from {src} (once; {bdir})")
    bdir.mkdir(parents=True, exist_ok=True)
    logf = bdir / "build.log"
    with open(logf, "w") as out:
        for cmd in (["cmake", "-S", str(src), "-B", str(bdir), "-DCMAKE_BUILD_TYPE=Release"],
                    ["cmake", "--build", str(bdir), "-j", str(os.cpu_count() or 2),
                     "--target", binary_name]):
            if subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT).returncode != 0:
                fail(f"building {name} failed: see {logf}")
    if not binary.is_file():
        fail(f"building {name} made no {binary}: see {logf}")
    return binary


# ---------------------------------------------------------------- instances
class Instance:
    def __init__(self, row, iid, map_path, scen, agents):
        self.row, self.id, self.map, self.scen, self.agents = row, iid, map_path, scen, agents


def paper_instances(bin_dir, out, per, seed, maps, agents):
    result = []
    for m in maps:
        for n in agents:
            row = f"{m}-{n}"
            d = out / "instances" / row
            if not (d / "index.csv").is_file():
                run_checked([str(bin_dir / "gen_instances"), "eval", "--map", m, "-N", str(n),
                             "--per", str(per), "--seed", str(seed), "--out", str(d),
                             "--no-progress", "-v", "0"])
            lines = (d / "index.csv").read_text().splitlines()
            head = lines[0].split(",")
            for line in lines[1:]:
                f = dict(zip(head, line.split(",")))
                result.append(Instance(row, f["id"], d / f["map"], d / f["scen"], int(f["agents"])))
    return result


def movingai_instances(shared, rows):
    result = []
    for name, scen, n in MOVINGAI_ROWS:
        row = f"{name}-{n}"
        if rows and row not in rows:
            continue
        d = shared / "maps" / "movingai"
        if not (d / f"{name}.map").is_file() or not (d / scen).is_file():
            log(f"{row}: {d}/{name}.map or {scen} absent, row skipped")
            continue
        result.append(Instance(row, f"{name}-{n}", d / f"{name}.map", d / scen, n))
    return result


def run_checked(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()[-400:]}")
    return r.stdout


# ---------------------------------------------------------------- one run
class Solver:
    """name, how to run it on an instance, and whether it may share the machine."""

    def __init__(self, name, kind, binary=None, flags=(), single_thread=False):
        self.name, self.kind, self.binary = name, kind, binary
        self.flags, self.single_thread = list(flags), single_thread

    def command(self, ins, limit, run_dir, seed=0):
        res = run_dir / "result.txt"
        if self.kind == "lacam3":
            return [str(self.binary), "-m", str(ins.map), "-i", str(ins.scen), "-N", str(ins.agents),
                    "-t", str(limit), "-o", str(res), "-v", "0", "-s", str(seed), *self.flags]
        if self.kind in ("lns", "tackle"):
            cmd = [str(self.binary), "-m", str(ins.map), "-a", str(ins.scen),
                   "--agentNum" if self.kind == "tackle" else "-k", str(ins.agents),
                   "-t", str(limit), "-o", str(run_dir / "out"),
                   "--outputPaths", str(run_dir / "paths.txt"), "--seed", str(seed)]
            # anytime: without --maxIterations both stop at their first solution
            cmd += ["--maxIterations", "100000000"]
            if self.kind == "tackle":  # the configuration its README runs
                cmd += ["--destroyStrategy", "RandomWalk", "--algorithm", "tackle-roulette",
                        "--k", "32"]
            return cmd + self.flags
        if self.kind == "expert":
            return [str(self.binary / "expert"), "-m", str(ins.map), "-i", str(ins.scen),
                    "-N", str(ins.agents), "-t", str(limit), "-o", str(res), "-v", "0", "-s", str(seed),
                    *self.flags]
        if self.kind == "lagat":
            return [str(self.binary / "solve"), "-m", str(ins.map), "-i", str(ins.scen),
                    "-N", str(ins.agents), "-t", str(limit), "-o", str(res), "-v", "0",
                    "-s", str(seed), "--mode", "lagat", *self.flags]
        raise ValueError(self.kind)


def lns_paths_to_result(paths_file, agents, out):
    """MAPF-LNS / TACKLE paths ("Agent i:(row,col)->...") as a lacam3 result.txt ((x,y) = (col,row))."""
    paths = {}
    for lineno, line in enumerate(Path(paths_file).read_text().splitlines(), 1):
        if not line.strip():
            continue
        m = re.match(r"Agent (\d+):(.*)$", line)
        if not m:
            raise ValueError(f"{paths_file}:{lineno}: expected 'Agent i:(row,col)->...'")
        cells = re.findall(r"\((\d+),(\d+)\)", m.group(2))
        if not cells:
            raise ValueError(f"{paths_file}:{lineno}: agent {m.group(1)} has an empty path")
        paths[int(m.group(1))] = [(int(c), int(r)) for r, c in cells]
    if sorted(paths) != list(range(agents)):
        raise ValueError(f"{paths_file}: paths for {len(paths)} agents, the instance has {agents}")
    horizon = max(len(p) for p in paths.values())
    lines = [f"agents={agents}", "solved=1", "solution="]
    for t in range(horizon):
        cells = (paths[i][min(t, len(paths[i]) - 1)] for i in range(agents))
        lines.append(f"{t}:" + "".join(f"({x},{y})," for x, y in cells))
    tmp = Path(str(out) + ".tmp")
    tmp.write_text("\n".join(lines) + "\n")
    tmp.replace(out)


def first_solution_ms(solver, run_dir):
    """What the solver says of its first solution's time, in ms (None when it does not say)."""
    if solver.kind in ("lns", "tackle"):
        # out-LNS.csv is the anytime LNS's: its "runtime of initial solution" is when the
        # first collision-free plan came. out-initLNS.csv (LNS2's repair) has a field of the
        # same name that is its first plan *with* collisions.
        csv = run_dir / "out-LNS.csv"
        rows = csv.read_text().splitlines() if csv.is_file() else []
        if len(rows) >= 2:
            f = dict(zip(rows[0].split(","), rows[-1].split(",")))
            v = f.get("runtime of initial solution")
            if v not in (None, ""):
                return 1000 * float(v)
        return None
    res = run_dir / "result.txt"
    if not res.is_file():
        return None
    for line in res.read_text().splitlines():
        if line.startswith("comp_time_initial_solution="):
            return float(line.split("=", 1)[1])
    return None


def run_one(solver, ins, limit, seed, run_dir, bin_dir, wall_limit):
    run_dir.mkdir(parents=True, exist_ok=True)
    for f in run_dir.iterdir():
        if f.is_file():
            f.unlink()
    cmd = solver.command(ins, limit, run_dir, seed)
    peak_file = run_dir / "peak_rss.kb"
    launch = [GNU_TIME, "-q", "-f", "%M", "-o", str(peak_file), *cmd] if GNU_TIME else cmd
    t0 = time.monotonic()
    with open(run_dir / "stdout.log", "w") as out, open(run_dir / "stderr.log", "w") as err:
        # ours run from the repository (solve finds its shipped models there)
        cwd = ROOT if solver.kind in OURS else run_dir
        p = subprocess.Popen(launch, stdout=out, stderr=err, cwd=cwd, start_new_session=True)
        timer = threading.Timer(wall_limit, lambda: os.killpg(p.pid, signal.SIGKILL))
        timer.start()
        _, status, usage = os.wait4(p.pid, 0)
        timer.cancel()
    wall = time.monotonic() - t0
    peak_kb, rss_by = usage.ru_maxrss, "wait4"  # at least this process's size (see GNU_TIME)
    try:
        peak_kb, rss_by = int(peak_file.read_text().split()[-1]), "time"
    except (OSError, ValueError, IndexError):
        pass  # no GNU time, or it was killed with the run
    rec = {"solver": solver.name, "row": ins.row, "instance": ins.id, "seed": seed, "limit_s": limit,
           "agents": ins.agents, "wall_s": round(wall, 2), "peak_rss_mb": round(peak_kb / 1024, 1),
           "peak_rss_by": rss_by, "exit": os.waitstatus_to_exitcode(status), "command": cmd,
           "solved": False}
    res = run_dir / "result.txt"
    try:
        if solver.kind in ("lns", "tackle") and (run_dir / "paths.txt").is_file():
            lns_paths_to_result(run_dir / "paths.txt", ins.agents, res)
    except ValueError as e:
        rec["problem"] = str(e)
    if res.is_file():
        chk = subprocess.run([str(bin_dir / "solve"), "check", "-m", str(ins.map), "-i", str(ins.scen),
                              "-N", str(ins.agents), str(res)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        line = chk.stdout.strip().splitlines()[-1] if chk.stdout.strip() else ""
        rec["check"] = line
        if chk.returncode == 0:
            f = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
            rec.update(solved=True, soc=int(f["soc"]), soc_lb=int(f["soc_lb"]))
    rec["first_ms"] = first_solution_ms(solver, run_dir) if rec["solved"] else None
    tmp = run_dir / "run.json.tmp"
    tmp.write_text(json.dumps(rec, indent=1) + "\n")
    tmp.replace(run_dir / "run.json")
    return rec


# ---------------------------------------------------------------- the table
def summarise(records, solvers, rows, limit):
    out = [f"### {limit} s", ""]
    head = "| row | " + " | ".join(s.name for s in solvers) + " |"
    out += [head, "|---" * (len(solvers) + 1) + "|"]
    for row in rows:
        cells = []
        for s in solvers:
            rs = [r for r in records if r["solver"] == s.name and r["row"] == row and r["limit_s"] == limit]
            if not rs:
                cells.append("-")
                continue
            ok = [r for r in rs if r["solved"]]
            ratio = statistics.mean(r["soc"] / r["soc_lb"] for r in ok) if ok else None
            firsts = [r["first_ms"] for r in ok if r.get("first_ms") is not None]
            first = f"{statistics.median(firsts):.0f}" if firsts else "?"
            rss = max(r["peak_rss_mb"] for r in rs)
            cells.append(f"{len(ok)}/{len(rs)} " + (f"**{ratio:.3f}**" if ratio else "—") +
                         f" {first} ms {rss:.0f} MB")
        out.append(f"| {row} | " + " | ".join(cells) + " |")
    return out


def paired_to_best_peer(records, ours, peers, rows, limit):
    """Per row: mean SoC/LB of `ours` over the instances both solved, against the best peer's (an
    instance's SoC/LB: the mean over the seeds the solver solved it with)."""
    lines = [f"{ours} against the best peer at {limit} s (rows where a peer solves; instances both solved, each the mean over its solved seeds):",
             "", "| row | ours | best peer | ratio |", "|---|---|---|---|"]
    ratios = []
    for row in rows:
        by = {}
        for r in records:
            if r["row"] == row and r["limit_s"] == limit and r["solved"]:
                by.setdefault(r["solver"], {}).setdefault(r["instance"], []).append(r["soc"] / r["soc_lb"])
        by = {s: {i: statistics.mean(v) for i, v in per.items()} for s, per in by.items()}
        if ours not in by:
            continue
        best = None
        for p in peers:
            if p not in by:
                continue
            common = set(by[ours]) & set(by[p])
            if not common:
                continue
            pv = statistics.mean(by[p][i] for i in common)
            ov = statistics.mean(by[ours][i] for i in common)
            if best is None or pv < best[1]:
                best = (p, pv, ov)
        if best is None:
            continue
        ratios.append(best[2] / best[1])
        lines.append(f"| {row} | {best[2]:.3f} | {best[1]:.3f} ({best[0]}) | {best[2] / best[1]:.3f} |")
    if ratios:
        lines.append(f"| mean | | | {statistics.mean(ratios):.3f} |")
    return lines


def paired_to(records, ref, names, limit, seed=0):
    """Each solver against `ref` per instance and seed (SoC ratio on the runs both solved): per
    row and over all pairs, the geometric mean with a 95% bootstrap interval."""
    import math
    import random
    by = {}
    for r in records:
        if r["limit_s"] == limit and r["solved"]:
            by.setdefault(r["solver"], {})[(r["row"], r["instance"], r.get("seed", 0))] = r["soc"]
    if ref not in by:
        return []
    lines = [f"Paired against {ref} at {limit} s (SoC ratio per instance and seed; < 1: better than {ref}):",
             "", "| solver | row | pairs | geo. mean | 95% interval | better / worse |",
             "|---|---|---|---|---|---|"]
    rng = random.Random(seed)

    def line(name, row, keys):
        logs = [math.log(by[name][k] / by[ref][k]) for k in keys]
        boots = sorted(statistics.mean(rng.choices(logs, k=len(logs))) for _ in range(2000))
        lo, hi = math.exp(boots[50]), math.exp(boots[1949])
        better = sum(1 for x in logs if x < 0)
        worse = sum(1 for x in logs if x > 0)
        return (f"| {name} | {row} | {len(keys)} | {math.exp(statistics.mean(logs)):.3f} | "
                f"[{lo:.3f}, {hi:.3f}] | {better} / {worse} |")

    for name in names:
        if name == ref or name not in by:
            continue
        keys = sorted(set(by[name]) & set(by[ref]))
        if not keys:
            continue
        rows = sorted({k[0] for k in keys}, key=lambda row: [k[0] for k in keys].index(row))
        if len(rows) > 1:
            for row in rows:
                lines.append(line(name, row, [k for k in keys if k[0] == row]))
        lines.append(line(name, "all" if len(rows) > 1 else rows[0], keys))
    return lines


# ---------------------------------------------------------------- main
def run_order(todo, solvers, interleave):
    """The jobs (solver, instance, limit, seed, dir) as batches of (multi-threaded runs, made one
    after another; single-threaded runs, made up to --jobs at once). Solver by solver: one batch,
    its multi-threaded runs in table order (an interrupted call leaves whole columns).
    Interleaved: a batch per limit, instance and seed, its multi-threaded runs in table order and
    reversed in the next batch, so a machine whose speed drifts slows every solver alike."""
    def batch(jobs, reverse=False):
        multi = sorted((j for j in jobs if not j[0].single_thread), key=lambda j: solvers.index(j[0]),
                       reverse=reverse)
        return multi, [j for j in jobs if j[0].single_thread]

    if not interleave:
        return [batch(todo)]
    groups = {}
    for j in todo:
        groups.setdefault((j[2], j[1].id, j[3]), []).append(j)
    return [batch(g, reverse=k % 2 == 1) for k, g in enumerate(groups.values())]


def main():
    ap = argparse.ArgumentParser(
        prog="bench/peers.sh", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Example: bench/peers.sh --lacam3 ~/src/lacam3 --lns ~/src/MAPF-LNS2 "
               "--tackle ~/src/counterfactual-mapf-lns --out /tmp/peers\n"
               "Ablation: bench/peers.sh ... --solvers expert --variant 'exp-g8=expert --refiner-group-size 8'")
    ap.add_argument("--lacam3", help="Kei18/lacam3 source folder (with its argparse submodule)")
    ap.add_argument("--lns", help="Jiaoyang-Li/MAPF-LNS2 source folder")
    ap.add_argument("--tackle", help="thomyphan/counterfactual-mapf-lns source folder")
    ap.add_argument("--out", default="/tmp/lagat-peers", help="results folder (resumed) [%(default)s]")
    ap.add_argument("--bin", default=str(ROOT / "build/bin"), help="lagat's binaries [%(default)s]")
    ap.add_argument("--shared", default=str(ROOT.parent / "shared"),
                    help="folder with maps/movingai (MovingAI rows) [%(default)s]")
    ap.add_argument("--solvers", default="lacam3,lns,tackle,expert,lagat",
                    help="solvers to run and show, in table order [%(default)s]")
    ap.add_argument("--variant", action="append", default=[], metavar="NAME=expert|lagat FLAGS",
                    help="one more of our solvers: NAME runs `expert FLAGS` or `solve --mode lagat FLAGS`")
    ap.add_argument("--times", default="10,30,60",
                    help="limits in s: 30 s runs every row, the others the 128-agent rows and "
                         "random-32-32-20 (and the rows --rows names) [%(default)s]")
    ap.add_argument("--rows", default="",
                    help="only these rows (e.g. dense-room-128,den520d-800), each at every limit of --times")
    ap.add_argument("--per", type=int, default=3, help="instances per paper-map row [%(default)s]")
    ap.add_argument("--seed", type=int, default=15, help="gen_instances eval seed (not training's) [%(default)s]")
    ap.add_argument("--seeds", type=int, default=1,
                    help="runs per instance and solver, with solver seeds 0..K-1 (one 30 s run of a "
                         "dense instance varies by several percent) [%(default)s]")
    ap.add_argument("--jobs", type=int, default=1,
                    help="single-threaded runs at once (lns, tackle, NAME with `--search-threads 1`); "
                         "multi-threaded runs always run alone [%(default)s]")
    ap.add_argument("--interleave", action="store_true",
                    help="run instance by instance (every solver on one instance and seed, then the "
                         "next) instead of solver by solver, so a machine whose speed drifts during "
                         "the call slows all solvers alike (paired ablations)")
    ap.add_argument("--fresh", default="", help="solvers whose runs are dropped and run again")
    ap.add_argument("--table-only", action="store_true", help="print the table of what has run")
    ap.add_argument("--paired", default="", metavar="REF",
                    help="also pair every solver with REF per instance (ablations)")
    a = ap.parse_args()
    if a.seeds < 1:
        fail(f"--seeds wants at least 1, got {a.seeds}")

    out = Path(a.out).resolve()
    bin_dir = Path(a.bin).resolve()
    for b in ("expert", "solve", "gen_instances"):
        if not (bin_dir / b).is_file():
            fail(f"{bin_dir / b} not found: build lagat first (cmake --build build)")
    order = [s for s in a.solvers.split(",") if s]
    solvers = []
    for s in order:
        if s in PEERS:
            src = getattr(a, s)
            if not src:
                if a.table_only:
                    solvers.append(Solver(s, s))
                    continue
                log(f"{s}: no source folder given (--{s} DIR), not run")
                continue
            binary = None if a.table_only else build_peer(s, src, out / "peer-builds")
            solvers.append(Solver(s, s, binary, single_thread=(s != "lacam3")))
        elif s in OURS:
            solvers.append(Solver(s, s, bin_dir))
        else:
            fail(f"unknown solver '{s}' ({', '.join(PEERS + OURS)}; more with --variant)")
    for v in a.variant:
        name, _, rest = v.partition("=")
        words = rest.split()
        if not name or not words or words[0] not in OURS:
            fail(f"--variant wants NAME=expert FLAGS or NAME=lagat FLAGS, got '{v}'")
        flags = words[1:]
        single = any(flags[i] == "--search-threads" and i + 1 < len(flags) and flags[i + 1] == "1"
                     for i in range(len(flags)))
        solvers.append(Solver(name, words[0], bin_dir, flags, single_thread=single))

    times = [int(t) for t in a.times.split(",") if t]
    want = set(r for r in a.rows.split(",") if r)
    paper_rows = [f"{m}-{n}" for m in PAPER_MAPS for n in PAPER_AGENTS]
    maps_needed = [m for m in PAPER_MAPS if not want or any(r.startswith(m + "-") for r in want)]
    instances = [i for i in paper_instances(bin_dir, out, a.per, a.seed, maps_needed, PAPER_AGENTS)
                 if not want or i.row in want]
    instances += movingai_instances(Path(a.shared), want)
    rows = [r for r in paper_rows + [f"{n}-{k}" for n, _, k in MOVINGAI_ROWS]
            if any(i.row == r for i in instances)]

    for name in (s for s in a.fresh.split(",") if s):
        if name in PEERS:
            log(f"--fresh {name}: dropping a peer's runs (they are kept by default)")
        shutil.rmtree(out / "runs" / name, ignore_errors=True)

    jobs = []  # (solver, instance, limit, seed, dir)
    for limit in times:
        for ins in instances:
            if limit != 30 and ins.row not in SHORT_LONG_ROWS and ins.row not in want:
                continue
            for seed in range(a.seeds):
                for s in solvers:
                    name = ins.id if seed == 0 else f"{ins.id}-seed{seed}"
                    d = out / "runs" / s.name / f"{limit}s" / ins.row / name
                    jobs.append((s, ins, limit, seed, d))
    todo = [j for j in jobs if not (j[4] / "run.json").is_file()]
    if not a.table_only and todo:
        if not GNU_TIME:
            log("no /usr/bin/time (Debian's `time`): peak RSS from wait4, at least this script's own size")
        secs = sum(j[2] for j in todo)
        log(f"{len(todo)} runs to do ({len(jobs) - len(todo)} kept), about {secs / 60:.0f} min of limits")
        done = [0]

        def go(j):
            s, ins, limit, seed, d = j
            rec = run_one(s, ins, limit, seed, d, bin_dir, wall_limit=1.5 * limit + 60)
            done[0] += 1
            what = (f"SoC/LB {rec['soc'] / rec['soc_lb']:.3f}" if rec["solved"]
                    else f"unsolved ({rec.get('problem') or rec.get('check') or 'exit ' + str(rec['exit'])})")
            log(f"[{done[0]}/{len(todo)}] {s.name} {limit}s {d.name}: {what}, {rec['peak_rss_mb']:.0f} MB")

        for multi, single in run_order(todo, solvers, a.interleave):
            for j in multi:
                go(j)
            with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
                list(pool.map(go, single))

    records = []
    for s, ins, limit, _, d in jobs:
        f = d / "run.json"
        if f.is_file():
            rec = json.loads(f.read_text())
            if rec.get("solved") and s.kind in ("lns", "tackle"):
                rec["first_ms"] = first_solution_ms(s, d)  # from its CSV, as run_one does
            records.append(rec)
    lines = ["Cells: solved/runs, **mean final SoC/LB** over the solved runs, median first-solution ms, "
             "peak RSS (max over runs).", ""]
    for limit in times:
        lines += summarise(records, solvers, rows, limit) + [""]
    peer_names = [s.name for s in solvers if s.kind in PEERS]
    for s in solvers:
        if s.kind in OURS and peer_names:
            for limit in times:
                lines += paired_to_best_peer(records, s.name, peer_names, rows, limit) + [""]
    if a.paired:
        for limit in times:
            lines += paired_to(records, a.paired, [s.name for s in solvers], limit) + [""]
    text = "\n".join(lines)
    print(text)
    (out / "table.md").write_text(text + "\n")


if __name__ == "__main__":
    main()
