#!/usr/bin/env python3
"""Unit tests of scripts/report.py (the evaluation report): statistics, the per-map
ablation table, the report command, and its errors on bad input."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

from results_csv import HEADER, load, script_path

REPORT = script_path("scripts/report.py")
report = load("report", "scripts/report.py")


def row(i, mp, agents, solver, solved, soc, lb, first_ms=100, final_ms=30000):
    loss = soc if solved else 0
    first_loss = soc + 10 if solved else -1
    return (f"i{i},{mp},{agents},{solver},{int(solved)},{soc if solved else 0},{lb},50,{loss},"
            f"{first_ms if solved else -1},{first_loss},{final_ms},30\n")


def write(path, lines):
    with open(path, "w") as f:
        f.write(HEADER + "".join(lines))


class Statistics(unittest.TestCase):
    def test_mean_and_t_interval_over_solved_instances(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "results.csv")
            # soc/lb 2, 3, 4 over solved runs; one unsolved run counts for success only.
            write(p, [row(0, "m", 64, "lagat", True, 200, 100), row(1, "m", 64, "lagat", True, 300, 100),
                      row(2, "m", 64, "lagat", True, 400, 100), row(3, "m", 64, "lagat", False, 0, 100)])
            st = report.summarise(report.read_rows([p]))[("m", 64, "lagat")]
        self.assertEqual((st["n"], st["solved"]), (4, 3))
        self.assertAlmostEqual(st["success"], 0.75)
        self.assertAlmostEqual(st["soc_lb"], 3.0)
        self.assertAlmostEqual(st["soc_lb_ci"], 4.30 * math.sqrt(1.0 / 3.0), places=6)  # t(0.975, 2 df)
        self.assertAlmostEqual(st["first_loss_lb"], 3.1)  # first loss = soc + 10
        self.assertAlmostEqual(st["final_ms"], 30000)

    def test_one_solved_run_has_no_interval(self):
        m, ci = report.mean_ci([2.5])
        self.assertEqual(m, 2.5)
        self.assertTrue(math.isnan(ci))

    def test_ablation_table_is_per_map_and_agent_count(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "results.csv")
            # lacam-star solves both sizes; lagat only the small one. Pooled, lagat
            # would look better; per agent count it is 1/1 vs 1/1 and 0/1 vs 1/1.
            write(p, [row(0, "m", 64, "lagat", True, 300, 100), row(1, "m", 128, "lagat", False, 0, 100),
                      row(2, "m", 64, "lacam-star", True, 200, 100), row(3, "m", 128, "lacam-star", True, 900, 100)])
            text = report.ablation_table(report.summarise(report.read_rows([p])))
        lines = text.splitlines()
        self.assertIn("m 64 success", lines[0])
        self.assertIn("m 128 success", lines[0])
        full = next(l for l in lines if l.startswith("| LaGAT (full)"))
        self.assertEqual(full, "| LaGAT (full) | 1/1 | 3.00 | 0/1 | — |")
        guidance = next(l for l in lines if l.startswith("| − guidance"))
        self.assertEqual(guidance.split(" | ")[1:], ["1/1", "2.00", "1/1", "9.00 |"])
        pretrain = next(l for l in lines if l.startswith("| − pre-training"))
        self.assertEqual(pretrain.count("n/a"), 4)


class Command(unittest.TestCase):
    def run_report(self, out_dir, *args):
        return subprocess.run([sys.executable, REPORT, out_dir, *args], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)

    def test_writes_the_report_from_result_files_below_the_folder(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "runs", "m", "lagat"))
            write(os.path.join(d, "runs", "m", "lagat", "results.csv"),
                  [row(0, "m", 64, "lagat", True, 300, 100), row(1, "m", 64, "lagat", True, 500, 100)])
            p = self.run_report(d)
            self.assertEqual(p.returncode, 0, p.stdout)
            with open(os.path.join(d, "report.md")) as f:
                text = f.read()
            self.assertIn("| m | 64 | lagat | 2/2 | 4.00 ± 12.71 |", text)
            self.assertFalse(os.path.exists(os.path.join(d, "report.md.tmp")))

    def test_renders_one_solution_per_map_into_a_self_contained_html(self):
        with tempfile.TemporaryDirectory() as d:
            write(os.path.join(d, "results.csv"),
                  [row(0, "m", 16, "lagat", True, 300, 100), row(1, "m", 32, "lagat", True, 700, 200),
                   row(2, "m", 64, "lagat", False, 0, 300), row(3, "m", 64, "lacam", True, 900, 300)])
            with open(os.path.join(d, "index.csv"), "w") as f:
                f.write("id,map,scen,agents,seed,kind\n" +
                        "".join(f"i{k},maps/m.map,scens/i{k}.scen,16,0,eval\n" for k in range(4)))
            # a stand-in for `solve render` that records its arguments in the SVG
            fake = os.path.join(d, "fake-solve")
            with open(fake, "w") as f:
                f.write("#!/bin/sh\nout=$8\necho \"<svg xmlns='http://www.w3.org/2000/svg'><!-- $* --></svg>\" > $out\n")
            os.chmod(fake, 0o755)
            p = subprocess.run([sys.executable, REPORT, d, "--index", os.path.join(d, "index.csv"),
                                "--solve", fake], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(os.path.join(d, "renders", "m.svg")) as f:
                svg = f.read()
            # lagat's solved run with the most agents: i1 (32 agents), its result file
            self.assertIn(os.path.join(d, "results", "lagat", "i1.txt"), svg)
            self.assertIn(os.path.join(d, "scens", "i1.scen"), svg)
            with open(os.path.join(d, "report.md")) as f:
                self.assertIn("](renders/m.svg)", f.read())
            with open(os.path.join(d, "report.html")) as f:
                page = f.read()
            self.assertIn("<svg xmlns='http://www.w3.org/2000/svg'><!--", page)  # inlined
            self.assertIn("<td>m</td><td>32</td><td>lagat</td>", page)
            self.assertNotIn("src=", page)  # nothing to fetch

    def test_bad_input_names_file_and_line_and_keeps_the_old_report(self):
        with tempfile.TemporaryDirectory() as d:
            old = os.path.join(d, "report.md")
            with open(old, "w") as f:
                f.write("previous report\n")
            bad = os.path.join(d, "results.csv")
            write(bad, [row(0, "m", 64, "lagat", True, 300, 100), "i1,m,64,lagat,1,abc,100,50,300,1,1,1,30\n"])
            p = self.run_report(d)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn(f"{bad}:3: soc is not a number: 'abc'", p.stdout)
            self.assertNotIn("Traceback", p.stdout)
            with open(old) as f:
                self.assertEqual(f.read(), "previous report\n")

    def test_missing_columns_and_short_rows(self):
        with tempfile.TemporaryDirectory() as d:
            p1 = os.path.join(d, "a.csv")
            with open(p1, "w") as f:
                f.write("id,map,agents\nx,m,4\n")
            p = self.run_report(d, "--csv", p1)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn(f"{p1}:1: missing column(s) solver", p.stdout)
            p2 = os.path.join(d, "b.csv")
            write(p2, ["i0,m,64,lagat,1\n"])
            p = self.run_report(d, "--csv", p2)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn(f"{p2}:2: wrong number of fields", p.stdout)

    def test_no_results_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            p = self.run_report(d)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("no results.csv", p.stdout)


if __name__ == "__main__":
    unittest.main()
