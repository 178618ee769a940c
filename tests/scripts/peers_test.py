#!/usr/bin/env python3
"""Unit tests of bench/peers.py's pure parts: the peers' path files as result.txt, the tables."""
import os
import tempfile
import unittest

from results_csv import load, run_script

peers = load("peers", "bench/peers.py")


def rec(solver, row, iid, soc, lb=100, solved=True, first=5.0, rss=10.0, seed=0):
    return {"solver": solver, "row": row, "instance": iid, "seed": seed, "limit_s": 30,
            "solved": solved, "soc": soc, "soc_lb": lb, "first_ms": first, "peak_rss_mb": rss}


class PathsToResult(unittest.TestCase):
    def convert(self, text, agents):
        with tempfile.TemporaryDirectory() as d:
            src, out = os.path.join(d, "paths.txt"), os.path.join(d, "result.txt")
            with open(src, "w") as f:
                f.write(text)
            peers.lns_paths_to_result(src, agents, out)
            with open(out) as f:
                return f.read().splitlines()

    def test_rows_and_columns_become_x_y_and_short_paths_wait_at_their_end(self):
        lines = self.convert("Agent 0:(0,1)->(1,1)->(2,1)->\nAgent 1:(3,4)->\n", 2)
        self.assertEqual(lines[:3], ["agents=2", "solved=1", "solution="])
        self.assertEqual(lines[3:], ["0:(1,0),(4,3),", "1:(1,1),(4,3),", "2:(1,2),(4,3),"])

    def test_a_bad_line_names_the_file_and_line(self):
        with self.assertRaisesRegex(ValueError, r"paths.txt:2: expected 'Agent i:"):
            self.convert("Agent 0:(0,0)->\nagent one\n", 1)

    def test_missing_agents_are_an_error(self):
        with self.assertRaisesRegex(ValueError, "paths for 1 agents, the instance has 2"):
            self.convert("Agent 0:(0,0)->\n", 2)


class FirstSolution(unittest.TestCase):
    def test_the_lns_first_solution_is_the_anytime_csvs_not_the_repairs(self):
        head = "runtime,solution cost,runtime of initial solution,solver name\n"
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "out-initLNS.csv"), "w") as f:
                f.write(head + "8.8,5357,0.078,InitLNS(PP)\n")  # its first plan, with collisions
            solver = peers.Solver("lns", "lns")
            self.assertIsNone(peers.first_solution_ms(solver, peers.Path(d)))
            with open(os.path.join(d, "out-LNS.csv"), "w") as f:
                f.write(head + "30,4809,8.41887,LNS(PP;PP)\n")
            self.assertAlmostEqual(peers.first_solution_ms(solver, peers.Path(d)), 8418.87)


class Tables(unittest.TestCase):
    def test_cells_count_solved_runs_and_mean_only_those(self):
        solvers = [peers.Solver("lns", "lns"), peers.Solver("expert", "expert")]
        records = [rec("lns", "r", "a", 120), rec("lns", "r", "b", 0, solved=False, rss=30.0),
                   rec("expert", "r", "a", 110), rec("expert", "r", "b", 130)]
        lines = peers.summarise(records, solvers, ["r"], 30)
        self.assertIn("| r | 1/2 **1.200** 5 ms 30 MB | 2/2 **1.200** 5 ms 10 MB |", lines)

    def test_against_the_best_peer_on_the_instances_both_solved(self):
        records = [rec("lns", "r", "a", 120), rec("tackle", "r", "a", 125),
                   rec("tackle", "r", "b", 150), rec("expert", "r", "a", 108),
                   rec("expert", "r", "b", 140)]
        lines = peers.paired_to_best_peer(records, "expert", ["lns", "tackle"], ["r"], 30)
        self.assertIn("| r | 1.080 | 1.200 (lns) | 0.900 |", lines)
        self.assertIn("| mean | | | 0.900 |", lines)

    def test_against_the_best_peer_an_instance_is_the_mean_over_its_solved_seeds(self):
        records = [rec("lns", "r", "a", 120, seed=0), rec("lns", "r", "a", 0, solved=False, seed=1),
                   rec("lns", "r", "a", 100, seed=2), rec("expert", "r", "a", 110, seed=0),
                   rec("expert", "r", "a", 100, seed=1), rec("expert", "r", "a", 120, seed=2)]
        lines = peers.paired_to_best_peer(records, "expert", ["lns"], ["r"], 30)
        self.assertIn("| r | 1.100 | 1.100 (lns) | 1.000 |", lines)

    def test_paired_runs_are_matched_by_seed(self):
        records = [rec("ref", "r", "a", 100, seed=0), rec("ref", "r", "a", 200, seed=1),
                   rec("x", "r", "a", 90, seed=0), rec("x", "r", "a", 180, seed=1)]
        row = [l for l in peers.paired_to(records, "ref", ["x"], 30) if l.startswith("| x |")][0]
        self.assertTrue(row.startswith("| x | r | 2 | 0.900 | [0.900, 0.900] |"), row)

    def test_paired_ratios_and_counts(self):
        records = [rec("ref", "r", i, 100) for i in "abcd"]
        records += [rec("x", "r", i, s) for i, s in zip("abcd", (90, 95, 90, 105))]
        lines = peers.paired_to(records, "ref", ["ref", "x"], 30)
        row = [l for l in lines if l.startswith("| x |")][0]
        self.assertTrue(row.startswith("| x | r | 4 | 0.948 |"), row)
        self.assertTrue(row.endswith("| 3 / 1 |"), row)

    def test_paired_per_row_and_over_all_rows(self):
        records = [rec("ref", row, i, 100) for row in "rs" for i in "ab"]
        records += [rec("x", "r", "a", 90), rec("x", "r", "b", 90),
                    rec("x", "s", "a", 110), rec("x", "s", "b", 110)]
        lines = [l for l in peers.paired_to(records, "ref", ["x"], 30) if l.startswith("| x |")]
        self.assertEqual([l.split(" | ")[1] for l in lines], ["r", "s", "all"])
        self.assertTrue(lines[0].startswith("| x | r | 2 | 0.900 | [0.900, 0.900] |"), lines[0])
        self.assertTrue(lines[2].endswith("| 2 / 2 |"), lines[2])


class Commands(unittest.TestCase):
    def test_every_solver_gets_the_runs_seed(self):
        ins = peers.Instance("r", "a", peers.Path("m.map"), peers.Path("s.scen"), 4)
        d = peers.Path("/tmp/run")
        for kind, flag in (("lacam3", "-s"), ("lns", "--seed"), ("tackle", "--seed"),
                           ("expert", "-s"), ("lagat", "-s")):
            cmd = peers.Solver(kind, kind, peers.Path("/bin")).command(ins, 30, d, seed=3)
            self.assertEqual(cmd[cmd.index(flag) + 1], "3", (kind, cmd))


class RunOrder(unittest.TestCase):
    def jobs(self):
        a, b = peers.Solver("a", "expert"), peers.Solver("b", "expert")
        one = peers.Solver("one", "expert", flags=("--search-threads", "1"), single_thread=True)
        ins = [peers.Instance("r", i, peers.Path("m.map"), peers.Path(i + ".scen"), 4) for i in ("x", "y")]
        todo = [(s, i, 10, seed, None) for i in ins for seed in (0, 1) for s in (a, b, one)]
        return [a, b, one], todo

    @staticmethod
    def names(batches):
        def name(jobs):
            return [f"{s.name}:{ins.id}{seed}" for s, ins, _, seed, _ in jobs]
        return [(name(m), name(s)) for m, s in batches]

    def test_solver_by_solver_is_one_batch_with_whole_columns(self):
        solvers, todo = self.jobs()
        self.assertEqual(self.names(peers.run_order(todo, solvers, False)),
                         [(["a:x0", "a:x1", "a:y0", "a:y1", "b:x0", "b:x1", "b:y0", "b:y1"],
                           ["one:x0", "one:x1", "one:y0", "one:y1"])])

    def test_interleaved_runs_each_instance_and_seed_in_turn_alternating_the_order(self):
        solvers, todo = self.jobs()
        self.assertEqual(self.names(peers.run_order(todo, solvers, True)),
                         [(["a:x0", "b:x0"], ["one:x0"]), (["b:x1", "a:x1"], ["one:x1"]),
                          (["a:y0", "b:y0"], ["one:y0"]), (["b:y1", "a:y1"], ["one:y1"])])


class Cli(unittest.TestCase):
    def test_missing_binaries_are_a_clear_error(self):
        with tempfile.TemporaryDirectory() as d:
            r = run_script("bench/peers.py", ["--bin", d, "--out", d])
        self.assertEqual(r.returncode, 2)
        self.assertIn("build lagat first", r.stderr)

    def run_with_fake_binaries(self, *args):
        """bench/peers.py with empty stand-ins for lagat's binaries and no solvers."""
        with tempfile.TemporaryDirectory() as d:
            for b in ("expert", "solve", "gen_instances"):
                open(os.path.join(d, b), "w").close()
            return run_script("bench/peers.py", ["--bin", d, "--out", d, "--solvers", "", *args])

    def test_a_bad_variant_is_rejected(self):
        r = self.run_with_fake_binaries("--variant", "x=lacam3 -t 1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--variant wants NAME=expert FLAGS", r.stderr)

    def test_seeds_below_one_are_rejected(self):
        r = self.run_with_fake_binaries("--seeds", "0")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--seeds wants at least 1", r.stderr)


if __name__ == "__main__":
    unittest.main()
