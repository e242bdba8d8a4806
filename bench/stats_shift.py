#!/usr/bin/python3
"""How far the hop statistics of two runs lie apart, in combined standard
errors: the check that a change which moves seeded outputs moves the
statistics by no more than their noise (docs/accuracy.md).

    bench/stats_shift.py BEFORE_DIR AFTER_DIR

Each directory is the --out of a `saltbed run`. Over hops 3 and later that
end in an impact, each statistic's mean and its standard error over
trajectories (the trajectory means' sd / sqrt(count)) are printed for both
runs, with (after - before) / sqrt(se_before^2 + se_after^2).
"""

import csv
import math
import os
import sys
from collections import defaultdict

sys.dont_write_bytecode = True
COLUMNS = ("length", "apex_y", "duration", "mean_velocity")
FIRST_HOP = 3  # hops 0 to 2 carry the start


def statistics(directory):
    path = os.path.join(directory, "hops.csv")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as error:
        print(f"stats_shift.py: {directory}: cannot read {path}: {error.strerror}", file=sys.stderr)
        sys.exit(2)
    result = {}
    for column in COLUMNS:
        per = defaultdict(list)
        for row in rows:
            if int(row["hop"]) >= FIRST_HOP and row["outcome"] == "impact":
                per[row["trajectory"]].append(float(row[column]))
        means = [sum(v) / len(v) for v in per.values() if v]
        values = [x for v in per.values() for x in v]
        if len(means) < 2:
            print(f"stats_shift.py: {directory}: fewer than 2 trajectories with hops >= {FIRST_HOP}",
                  file=sys.stderr)
            sys.exit(2)
        centre = sum(means) / len(means)
        sd = math.sqrt(sum((m - centre) ** 2 for m in means) / (len(means) - 1))
        result[column] = (sum(values) / len(values), sd / math.sqrt(len(means)))
    return result


def main():
    if len(sys.argv) != 3:
        print("usage: bench/stats_shift.py BEFORE_DIR AFTER_DIR", file=sys.stderr)
        return 2
    before, after = statistics(sys.argv[1]), statistics(sys.argv[2])
    print("| quantity | before | after | shift |")
    print("|---|---|---|---|")
    for column in COLUMNS:
        (m0, s0), (m1, s1) = before[column], after[column]
        shift = (m1 - m0) / math.sqrt(s0 * s0 + s1 * s1)
        print(f"| {column} | {m0:.6g} +- {s0:.2g} | {m1:.6g} +- {s1:.2g} | {shift:+.2f} combined SE |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
