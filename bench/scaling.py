#!/usr/bin/python3
"""How saltbed's cost grows, measured in one run: hops per second against
hops per trajectory, against trajectories, on one thread and on two, with
the peak resident memory of each run.

    bench/scaling.py --saltbed build/saltbed [--out DIR] [--quick]

Each row is one `saltbed run assets/scenes/default.toml` under
/usr/bin/time -f %M (peak resident memory, KB). hops per second is the
run's hop rows over summary.json's performance.seconds (the simulation and
the writing of its rows, not the program's start). Prints a Markdown table
for docs/performance.md. --quick runs a tenth of the trajectories (the
longest row, one trajectory of 10^5 hops, stays).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "assets", "scenes", "default.toml")


def fail(option, message):
    print(f"scaling.py: {option}: {message}", file=sys.stderr)
    sys.exit(2)


def run(saltbed, trajectories, hops, threads, out):
    """One run; returns (hop rows, seconds, hops per second, peak KB)."""
    command = ["/usr/bin/time", "-f", "%M", saltbed, "run", SCENE,
               "--trajectories", str(trajectories), "--hops", str(hops),
               "--threads", str(threads), "--seed", "1", "--out", out]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"scaling.py: {' '.join(command[3:])} failed:\n{done.stderr}")
    peak_kb = int(done.stderr.strip().splitlines()[-1])
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    seconds = summary["performance"]["seconds"]
    with open(os.path.join(out, "hops.csv"), encoding="utf-8") as f:
        rows = sum(1 for _ in f) - 1
    return rows, seconds, rows / seconds, peak_kb


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--saltbed", required=True, help="the saltbed binary")
    parser.add_argument("--out", help="working directory (default: a temporary one)")
    parser.add_argument("--quick", action="store_true", help="a tenth of the trajectories")
    args = parser.parse_args()
    if not (os.path.isfile(args.saltbed) and os.access(args.saltbed, os.X_OK)):
        fail("--saltbed", f"{args.saltbed!r} is not an executable file")
    if args.out is not None and not args.out.strip():
        fail("--out", "an empty directory name")
    scale = 10 if args.quick else 1
    work = args.out if args.out is not None else tempfile.mkdtemp(prefix="saltbed-scaling-")
    try:
        os.makedirs(work, exist_ok=True)
    except OSError as error:
        fail("--out", f"cannot make {work!r}: {error.strerror}")
    out = os.path.join(work, "run")

    # (what varies, trajectories, hops, threads): about 2 10^5 hops a row
    # where the row's own size allows.
    rows = []
    for hops in (10, 100, 1000, 10000, 100000):
        trajectories = max(1, 200000 // (hops * scale))
        rows.append(("hops per trajectory", trajectories, hops, 1))
    for trajectories in (1, 10, 100, 1000, 10000):
        rows.append(("trajectories", max(1, trajectories // scale), 100, 1))
    for threads in (1, 2):
        rows.append(("threads", 2000 // scale, 100, threads))

    print("| varied | trajectories | hops per trajectory | threads | hop rows | seconds "
          "| hops/s | peak memory (KB) |")
    print("|---|---|---|---|---|---|---|---|")
    speed = {}
    for varied, trajectories, hops, threads in rows:
        n, seconds, rate, peak = run(args.saltbed, trajectories, hops, threads, out)
        if varied == "threads":
            speed[threads] = rate
        print(f"| {varied} | {trajectories} | {hops} | {threads} | {n} | {seconds:.3f} "
              f"| {rate:,.0f} | {peak} |".replace(",", " "), flush=True)
    if 1 in speed and 2 in speed:
        print(f"\nspeed-up on 2 threads: {speed[2] / speed[1]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
