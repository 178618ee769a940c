#!/usr/bin/env python3
"""Unit tests of bench/bench_table.py (bench/solve_bench.sh's tables)."""
import os
import tempfile
import unittest

from results_csv import HEADER, run_script


def row(iid, solver, solved, soc, first_ms=20):
    return f"{iid},m,64,{solver},{int(solved)},{soc if solved else 0},100,50,{soc},{first_ms},{soc + 50},30000,30\n"


def run(args):
    return run_script("bench/bench_table.py", args)


class Tables(unittest.TestCase):
    def test_cells_time_table_and_verdict(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "lagat.csv"), os.path.join(d, "star.csv")
            with open(a, "w") as f:
                f.write(HEADER + row("i0", "lagat", 1, 150) + row("i1", "lagat", 1, 250, 40))
            with open(b, "w") as f:
                f.write(HEADER + row("i0", "lacam-star", 1, 200) + row("i1", "lacam-star", 0, 0))
            os.makedirs(os.path.join(d, "results", "lagat"))
            with open(os.path.join(d, "results", "lagat", "i0.txt"), "w") as f:
                f.write("num_high_level_node=1000\nmodel_calls=10\nmodel_inference_ms=95\n"
                        "model_featurise_ms=5\nfirst_solution_from=unguided\nsolution=\n0:(1,2)\n")
            out = run(["--time", "30", a, b])
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("30 s per run", out.stdout)
        # lagat: 2/2 solved, mean SoC/LB (1.5 + 2.5) / 2 = 2, mean first 30 ms, first loss (2 + 3) / 2
        self.assertIn("| m | 64 | 2/2, **2.000**, 30 ms / 2.50 | 1/2, 2.000, 20 ms / 2.50 |", out.stdout)
        self.assertIn("| m | 64 | lagat | 1000 | — | 10 | 10.0 | 1/1 |", out.stdout)
        self.assertIn("- m 64: 2.000 vs 2.000, 2 vs 1 solved: not better", out.stdout)

    def test_unsolved_row_and_bad_input(self):
        with tempfile.TemporaryDirectory() as d:
            a = os.path.join(d, "a.csv")
            with open(a, "w") as f:
                f.write(HEADER + row("i0", "lacam", 0, 0))
            out = run([a])
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("| m | 64 | 0/1, — |", out.stdout)
            with open(a, "w") as f:
                f.write(HEADER + "i0,m,64,lacam,1,x,100,50,1,1,1,1,30\n")
            out = run([a])
        self.assertEqual(out.returncode, 1)
        self.assertIn(f"{a}:2: soc is not a number", out.stderr)
        out = run([os.path.join(tempfile.gettempdir(), "absent-bench-table.csv")])
        self.assertEqual(out.returncode, 1)
        self.assertIn("No such file", out.stderr)


if __name__ == "__main__":
    unittest.main()
