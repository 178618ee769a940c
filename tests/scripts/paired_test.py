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
