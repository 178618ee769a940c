#!/usr/bin/env python3
"""compare_tables.py REF GOT KEY EXACT [OPTIMAL]: the rows of two batch tables
(expert.csv, results.csv) after a kill and a rerun. KEY: comma list of the
columns that name a row (id[,solver]); EXACT: columns that must be equal in every
row; OPTIMAL: columns that must be equal where the reference row is proven
optimal (soc == soc_lb): an anytime solver's other rows depend on timing.
Prints the differences and exits 1 when there are any."""
import csv
import sys


def rows(path, key):
    out = {}
    for r in csv.DictReader(open(path)):
        k = tuple(r[c] for c in key)
        if k in out:
            print(f"{path}: a second row for {k}")
            sys.exit(1)
        out[k] = r
    return out


def main():
    ref_path, got_path, key, exact = sys.argv[1:5]
    optimal = sys.argv[5].split(",") if len(sys.argv) > 5 and sys.argv[5] else []
    key, exact = key.split(","), exact.split(",")
    ref, got = rows(ref_path, key), rows(got_path, key)
    bad = [f"missing {k}" for k in ref if k not in got] + [f"extra {k}" for k in got if k not in ref]
    for k, r in ref.items():
        g = got.get(k)
        if g is None:
            continue
        cols = exact + (optimal if r.get("soc") == r.get("soc_lb") else [])
        for c in cols:
            if r[c] != g[c]:
                bad.append(f"{k}: {c} {r[c]} -> {g[c]}")
    for b in bad[:10]:
        print(b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
