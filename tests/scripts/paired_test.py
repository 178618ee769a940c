#!/usr/bin/env python3
"""Unit tests of bench/paired.py (per-instance comparison against a reference solver)."""
import math
import os
import tempfile
import unittest

from results_csv import HEADER, load, run_script

paired = load("paired", "bench/paired.py")


def row(iid, solver, solved, soc, first=0):
    return f"{iid},m,64,{solver},{int(solved)},{soc},100,50,{soc},10,{first or soc + 10},30000,30\n"


def run(args):
    return run_script("bench/paired.py", args)


class SignTest(unittest.TestCase):
    def test_exact_two_sided_values(self):
        self.assertAlmostEqual(paired.sign_test_p(8, 0), 2 / 256)
        self.assertAlmostEqual(paired.sign_test_p(0, 8), 2 / 256)
        self.assertAlmostEqual(paired.sign_test_p(3, 1), 2 * 5 / 16)
        self.assertEqual(paired.sign_test_p(2, 2), 1.0)
        self.assertEqual(paired.sign_test_p(0, 0), 1.0)

    def test_bootstrap_interval_brackets_the_mean(self):
        logs = [math.log(x) for x in (0.8, 0.9, 0.95, 1.1)]
        lo, hi = paired.bootstrap_interval(logs)
        gm = math.exp(sum(logs) / len(logs))
        self.assertLess(lo, gm)
        self.assertGreater(hi, gm)
        self.assertTrue(math.isnan(paired.bootstrap_interval([0.1])[0]))


class Table(unittest.TestCase):
    def test_pairs_only_instances_both_solved(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            with open(a, "w") as f:  # lagat: 0.5x and 2x the expert on i0/i1; i2 unsolved
                f.write(HEADER + row("i0", "lagat", 1, 100) + row("i1", "lagat", 1, 400) +
                        row("i2", "lagat", 0, 0))
            with open(b, "w") as f:
                f.write(HEADER + row("i0", "lacam-star", 1, 200) + row("i1", "lacam-star", 1, 200) +
                        row("i2", "lacam-star", 1, 200) + row("i3", "lacam-star", 1, 200))
            out = run([a, b])
        self.assertEqual(out.returncode, 0, out.stderr)
        line = [l for l in out.stdout.splitlines() if l.startswith("| m | 64")][0]
        self.assertIn("2: 1.000", line)  # sqrt(0.5 * 2) = 1, over the 2 pairs
        self.assertIn("1/1/0, p 1.00", line)

    def test_first_solution_metric(self):
        with tempfile.TemporaryDirectory() as d:
            a = os.path.join(d, "a.csv")
            with open(a, "w") as f:
                f.write(HEADER + row("i0", "lagat", 1, 100, first=300) +
                        row("i0", "lacam-star", 1, 100, first=600))
            out = run(["--metric", "first", a])
        self.assertIn("1: 0.500", out.stdout)


class Repeats(unittest.TestCase):
    def two_runs(self, d, run1, run2):
        """Two runs' results.csv: lagat's (solved, soc) on i0 and i1 per run, lacam-star at 200
        on both instances in both runs. Returns paired.py's output."""
        paths = []
        for k, lagat in enumerate((run1, run2)):
            path = os.path.join(d, f"r{k + 1}.csv")
            with open(path, "w") as f:
                f.write(HEADER + "".join(row(iid, "lagat", ok, soc) for iid, (ok, soc) in
                                         zip(("i0", "i1"), lagat)) +
                        row("i0", "lacam-star", 1, 200) + row("i1", "lacam-star", 1, 200))
            paths.append(path)
        return run(paths)

    @staticmethod
    def row_line(out):
        return [l for l in out.stdout.splitlines() if l.startswith("| m | 64")][0]

    def test_geometric_mean_over_runs_and_the_run_count(self):
        # lagat 100 then 400 on i0, 400 then 100 on i1: per instance sqrt(100 * 400) = 200,
        # the expert's 200, so level on both instances.
        with tempfile.TemporaryDirectory() as d:
            out = self.two_runs(d, [(1, 100), (1, 400)], [(1, 400), (1, 100)])
        self.assertEqual(out.returncode, 0, out.stderr)
        line = self.row_line(out)
        self.assertIn("2x2: 1.000", line)
        self.assertIn("0/0/2, p 1.00", line)
        # the run-to-run table: each run is a factor 2 from its instance's mean (log 2 = 69.3%)
        spread = out.stdout.split("Run-to-run spread")[1]
        self.assertIn("| m | 64 | 69.3% | 0.0% |", spread)

    def test_interval_covers_run_noise(self):
        # One instance pair differs between runs, so the two-level interval is wider than the
        # one-run interval of the same instances' first runs.
        pairs = [([math.log(0.9), math.log(1.1)], [0.0, 0.0]), ([math.log(0.95)] * 2, [0.0] * 2),
                 ([math.log(1.0)] * 2, [0.0] * 2), ([math.log(0.92)] * 2, [0.0] * 2)]
        lo2, hi2 = paired.paired_bootstrap(pairs)
        lo1, hi1 = paired.bootstrap_interval([math.log(x) for x in (0.9, 0.95, 1.0, 0.92)])
        self.assertLess(lo2, 1.0)
        self.assertGreater(hi2 - lo2, hi1 - lo1)

    def test_an_unsolved_run_drops_the_instance(self):
        with tempfile.TemporaryDirectory() as d:
            out = self.two_runs(d, [(1, 100), (1, 100)], [(0, 0), (1, 100)])
        self.assertIn("1x2: 0.500", self.row_line(out))

    def test_one_run_per_instance_has_no_spread_table(self):
        with tempfile.TemporaryDirectory() as d:
            one = os.path.join(d, "one.csv")
            with open(one, "w") as f:
                f.write(HEADER + row("i0", "lagat", 1, 100) + row("i0", "lacam-star", 1, 200))
            out = run([one])
        self.assertIn("1: 0.500", out.stdout)
        self.assertNotIn("Run-to-run", out.stdout)


class Errors(unittest.TestCase):
    def test_missing_file_and_bad_row_and_no_reference(self):
        with tempfile.TemporaryDirectory() as d:
            missing = run([os.path.join(d, "none.csv")])
            self.assertNotEqual(missing.returncode, 0)
            self.assertIn("none.csv", missing.stderr)
            bad = os.path.join(d, "bad.csv")
            with open(bad, "w") as f:
                f.write(HEADER + "i0,m,sixty,lagat,1,100,100,50,100,10,110,30000,30\n")
            out = run([bad])
            self.assertNotEqual(out.returncode, 0)
            self.assertIn("bad.csv:2", out.stderr)
            ok = os.path.join(d, "ok.csv")
            with open(ok, "w") as f:
                f.write(HEADER + row("i0", "lagat", 1, 100))
            out = run([ok])
            self.assertNotEqual(out.returncode, 0)
            self.assertIn("lacam-star", out.stderr)


if __name__ == "__main__":
    unittest.main()
