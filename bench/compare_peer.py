#!/usr/bin/python3
"""saltbed against its scipy peer on the default scene, in one invocation.

    bench/compare_peer.py --saltbed build/saltbed [--trajectories 20 --hops 400
                          --saltbed-trajectories 200 --seed 1 --out DIR]

Runs `saltbed run assets/scenes/default.toml --threads 1 ...` and
bench/peer_scipy.py, then prints hops per second of both and their ratio,
and the hop statistics of both (hops >= 3 ending in an impact; mean and
cluster-robust standard error by trajectory, in D and u*) with the
difference in combined standard errors. saltbed's time is its summary.json
performance.seconds (the trajectories only, without writing the CSV files);
the peer's is its own integration time. Both count every hop row, hop 0
included. saltbed runs more trajectories by default: it costs seconds, and
its smaller standard errors sharpen the comparison.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
import peer_scipy  # noqa: E402  (the statistics are computed by the same code)

SCALES = {"length": ("D", peer_scipy.D), "apex_y": ("D", peer_scipy.D),
          "duration": ("D/u*", peer_scipy.T_SCALE),
          "mean_velocity": ("u*", peer_scipy.U_STAR)}


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for key in peer_scipy.STATISTICS:
            r[key] = float(r[key])
        r["trajectory"] = int(r["trajectory"])
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--saltbed", required=True, help="the saltbed binary")
    p.add_argument("--trajectories", default="20", help="peer trajectories (count)")
    p.add_argument("--hops", default="400", help="hops per trajectory, both (count)")
    p.add_argument("--saltbed-trajectories", default="200", help="saltbed trajectories (count)")
    p.add_argument("--seed", default="1", help="random seed of both (integer >= 0)")
    p.add_argument("--peer-max-step", default="0.01",
                   help="the peer's largest step (D/u*); inf: scipy's default")
    p.add_argument("--out", default=os.path.join("build", "peer"), help="output directory")
    a = p.parse_args()
    n = peer_scipy.integer(a.trajectories, "--trajectories", 1)
    hops = peer_scipy.integer(a.hops, "--hops", 1)
    n_saltbed = peer_scipy.integer(a.saltbed_trajectories, "--saltbed-trajectories", 1)
    seed = peer_scipy.integer(a.seed, "--seed", 0)
    peer_scipy.positive(a.peer_max_step, "--peer-max-step")
    if not (os.path.isfile(a.saltbed) and os.access(a.saltbed, os.X_OK)):
        print(f"compare_peer: --saltbed {a.saltbed!r} is not an executable file", file=sys.stderr)
        sys.exit(2)
    if not a.out.strip():
        print("compare_peer: --out must name a directory, got ''", file=sys.stderr)
        sys.exit(2)
    saltbed_out = os.path.join(a.out, "saltbed")
    peer_out = os.path.join(a.out, "peer")
    scene = os.path.join(ROOT, "assets", "scenes", "default.toml")
    subprocess.run([a.saltbed, "run", scene, "--threads", "1", "--trajectories", str(n_saltbed),
                    "--hops", str(hops), "--seed", str(seed), "--out", saltbed_out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(saltbed_out, "summary.json")) as f:
        summary = json.load(f)
    s_rows = read_rows(os.path.join(saltbed_out, "hops.csv"))
    s_rate = len(s_rows) / summary["performance"]["seconds"]
    peer = subprocess.run([sys.executable, os.path.join(HERE, "peer_scipy.py"),
                           "--trajectories", str(n), "--hops", str(hops), "--seed", str(seed),
                           "--out", peer_out, "--max-step", a.peer_max_step],
                          check=True, stdout=subprocess.PIPE, text=True)
    p_summary = json.loads(peer.stdout)
    p_rows = read_rows(os.path.join(peer_out, "hops.csv"))
    p_rate = p_summary["hops_per_second"]

    print(f"default scene, seed {seed}, {hops} hops per trajectory, one thread each; "
          f"peer max step {a.peer_max_step} D/u*")
    print(f"{'':24}{'saltbed':>14}{'scipy peer':>14}")
    print(f"{'trajectories':24}{n_saltbed:>14}{n:>14}")
    print(f"{'hop rows':24}{len(s_rows):>14}{len(p_rows):>14}")
    print(f"{'seconds':24}{summary['performance']['seconds']:>14.3f}{p_summary['seconds']:>14.3f}")
    print(f"{'hops per second':24}{s_rate:>14.0f}{p_rate:>14.1f}")
    print(f"saltbed / peer: {s_rate / p_rate:.0f} times the hops per second\n")
    s_stats = peer_scipy.hop_statistics(s_rows)
    p_stats = peer_scipy.hop_statistics(p_rows)
    print(f"hops >= 3 ending in an impact: saltbed {s_stats['length']['count']}, "
          f"peer {p_stats['length']['count']}; mean +- cluster-robust SE")
    print(f"{'statistic':22}{'saltbed':>18}{'scipy peer':>18}{'difference/SE':>15}")
    for key in peer_scipy.STATISTICS:
        unit, scale = SCALES[key]
        s, q = s_stats[key], p_stats[key]
        se = math.hypot(s["stderr_by_trajectory"], q["stderr_by_trajectory"])
        cell = lambda x: f"{x['mean'] / scale:.3f} +- {x['stderr_by_trajectory'] / scale:.3f}"
        print(f"{key + ' (' + unit + ')':22}{cell(s):>18}{cell(q):>18}"
              f"{(q['mean'] - s['mean']) / se:>+15.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
