#!/usr/bin/env python3
"""Reads a lagat dataset file with h5py only (no lagat code) and checks it
against the schema in docs/dataset.md: committed counts, offsets, starts equal
to the first trajectory row, every move a stay or a 4-neighbour step on a free
cell, no vertex or swap conflicts, the last row equal to the goals, and the
stored soc equal to the one recomputed from the trajectory.

Usage: check_h5py.py FILE [--expect-episodes N]
Prints one summary line; exits 0 when the file is consistent, 1 otherwise,
77 when h5py/numpy are missing (the test treats that as a skip)."""
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # pragma: no cover
    print("skip: %s" % e)
    sys.exit(77)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__)
        sys.exit(2)
    path = args[0]
    expect = int(args[args.index("--expect-episodes") + 1]) if "--expect-episodes" in args else None
    with h5py.File(path, "r") as f:
        if int(f.attrs["format_version"][0]) != 2:
            fail("format_version %s" % f.attrs["format_version"])
        n_maps, n_cells, n_eps, n_slots, n_pos = (int(x) for x in f.attrs["committed"])
        cells = f["maps/cells"][:n_cells]
        widths = f["maps/width"][:n_maps]
        heights = f["maps/height"][:n_maps]
        cell_off = f["maps/cell_offset"][:n_maps]
        ep = {k: f["episodes/" + k][:n_eps] for k in
              ("map_id", "num_agents", "makespan", "soc", "soc_lb", "agent_offset", "position_offset")}
        ids = [s.decode() if isinstance(s, bytes) else s for s in f["episodes/instance_id"][:n_eps]]
        starts = f["episodes/starts"][:n_slots]
        goals = f["episodes/goals"][:n_slots]
        positions = f["trajectories/positions"][:n_pos]
        agent_steps = 0
        for e in range(n_eps):
            m = int(ep["map_id"][e])
            w, h = int(widths[m]), int(heights[m])
            grid = cells[cell_off[m]:cell_off[m] + w * h].reshape(h, w)
            free = np.flatnonzero(grid.ravel() == 0)  # vertex id -> y * w + x
            n, T = int(ep["num_agents"][e]), int(ep["makespan"][e])
            a, p = int(ep["agent_offset"][e]), int(ep["position_offset"][e])
            traj = positions[p:p + (T + 1) * n].reshape(T + 1, n).astype(np.int64)
            if traj.max() >= len(free) or traj.min() < 0:
                fail("%s: vertex id off the map" % ids[e])
            xy = np.stack([free[traj] % w, free[traj] // w], axis=-1)  # (T+1, n, 2)
            if not np.array_equal(traj[0], starts[a:a + n]):
                fail("%s: starts differ from row 0" % ids[e])
            if not np.array_equal(traj[T], goals[a:a + n]):
                fail("%s: last row is not the goals" % ids[e])
            step = np.abs(np.diff(xy, axis=0)).sum(axis=-1)
            if (step > 1).any():
                fail("%s: a move that is not a stay or a neighbour step" % ids[e])
            for t in range(T + 1):
                if len(set(traj[t].tolist())) != n:
                    fail("%s: vertex conflict at t=%d" % (ids[e], t))
                if t > 0:
                    prev = {v: i for i, v in enumerate(traj[t - 1].tolist())}
                    for i in range(n):
                        j = prev.get(int(traj[t][i]))
                        if j is not None and j != i and traj[t][j] == traj[t - 1][i]:
                            fail("%s: swap conflict at t=%d" % (ids[e], t))
            # soc: per agent, the last t at which it is not at its goal, + 1
            soc = 0
            for i in range(n):
                away = np.flatnonzero(traj[:, i] != traj[T, i])
                soc += int(away[-1]) + 1 if len(away) else 0
            if soc != int(ep["soc"][e]):
                fail("%s: stored soc %d, recomputed %d" % (ids[e], ep["soc"][e], soc))
            agent_steps += n * T
    if expect is not None and n_eps != expect:
        fail("%d episodes, expected %d" % (n_eps, expect))
    print("ok: %d maps, %d episodes, %d agent-steps" % (n_maps, n_eps, agent_steps))


if __name__ == "__main__":
    main()
