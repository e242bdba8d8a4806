#!/usr/bin/python3
"""A seeded sweep of valid scenes through `saltbed run`: the check behind
docs/reliability.md's "a valid scene never aborts and never writes a NaN".

    bench/reliability_sweep.py --saltbed build/saltbed [--runs 1000] [--seed 1]
                               [--trajectories 8] [--hops 25]

Each run is the default scene with keys drawn at random within their
documented ranges (docs/scenes.md): grain and bed diameter, transport
stage, sigma_r, restitution and its law, friction, the bed model, the
effects, the drag law, the integrator and its tolerance. Every run must
exit 0, its folder must pass `saltbed verify`, and no field of hops.csv or
collisions.csv may be NaN or infinite. The sweep prints the hops, the
outcomes and every failure with the --set options that reproduce it, and
exits 1 if there was one. The reasons are those of hops that ended
neither in an impact nor at rest (summary.json's "reasons").
"""

import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "assets", "scenes", "default.toml")
BED_MODELS = ("kharlamov", "sekine_kikkawa", "nino_garcia", "loukertchenko", "lee_hsu")
INTEGRATORS = ("dormand_prince", "rk4", "explicit_euler", "exponential_euler")
DRAG_LAWS = ("yen", "schiller_naumann", "clift_gauvin")


def log_uniform(rng, lo, hi):
    return math.exp(rng.uniform(math.log(lo), math.log(hi)))


def draw_scene(rng):
    """The --set values of one run (strings as TOML values)."""
    diameter = log_uniform(rng, 0.2e-3, 5e-3)  # m: fine sand to fine gravel
    kinetic = rng.uniform(0.0, 0.5)
    integrator = rng.choice(INTEGRATORS)
    values = {
        "particle.diameter": repr(diameter),
        # The bed from half to twice the grain.
        "bed.mean_diameter": repr(diameter * log_uniform(rng, 0.5, 2.0)),
        "bed.sigma_r": repr(rng.uniform(0.0, 0.3)),
        "bed.model": f'"{rng.choice(BED_MODELS)}"',
        "flow.transport_stage": repr(log_uniform(rng, 0.5, 30.0)),
        "collision.restitution": repr(rng.uniform(0.0, 1.0)),
        "collision.restitution_law": f'"{rng.choice(("constant", "legendre"))}"',
        "collision.kinetic_friction": repr(kinetic),
        "collision.static_friction": repr(kinetic + rng.uniform(0.0, 0.3)),
        "effects.magnus": rng.choice(("true", "false")),
        "effects.rotation": rng.choice(("true", "false")),
        # The Basset history costs about three hops; one run in five.
        "effects.basset": "true" if rng.random() < 0.2 else "false",
        "forces.drag_law": f'"{rng.choice(DRAG_LAWS)}"',
        "numerics.integrator": f'"{integrator}"',
    }
    if integrator == "dormand_prince":
        values["numerics.tolerance"] = repr(log_uniform(rng, 1e-9, 1e-3))
    else:
        values["numerics.step"] = repr(log_uniform(rng, 2e-5, 2e-4))
    return values


def non_finite_fields(path):
    """Count of NaN or infinite numeric fields in a CSV file (0 if absent)."""
    if not os.path.exists(path):
        return 0
    count = 0
    with open(path, newline="", encoding="utf-8") as f:
        for row in csv.reader(f):
            for field in row:
                low = field.lower()
                if "nan" in low or "inf" in low:
                    count += 1
    return count


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--saltbed", required=True, help="the saltbed binary")
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--trajectories", type=int, default=8)
    parser.add_argument("--hops", type=int, default=25)
    args = parser.parse_args()
    # Upper bounds: 10^6 runs take about two and a half days at the measured
    # 0.22 s a run; a run's own counts are bounded by saltbed itself.
    for name, most in (("runs", 10**6), ("trajectories", 10**9), ("hops", 10**9)):
        if not 1 <= getattr(args, name) <= most:
            parser.error(f"--{name} must be in [1, {most}]")
    if not os.access(args.saltbed, os.X_OK):
        parser.error(f"--saltbed: {args.saltbed} is not an executable")

    rng = random.Random(args.seed)
    outcomes = {}
    reasons = {}  # of the hops that ended neither in an impact nor at rest
    hops = 0
    failures = []
    durations = []  # (seconds, run, values)
    started = time.monotonic()
    with tempfile.TemporaryDirectory() as work:
        for k in range(args.runs):
            values = draw_scene(rng)
            sets = [f"--set={key}={value}" for key, value in values.items()]
            out = os.path.join(work, f"run{k}")
            command = [args.saltbed, "run", SCENE, "--trajectories", str(args.trajectories),
                       "--hops", str(args.hops), "--seed", str(k), "--out", out] + sets
            run_started = time.monotonic()
            done = subprocess.run(command, capture_output=True, text=True)
            durations.append((time.monotonic() - run_started, k, values))
            if done.returncode != 0:
                failures.append((k, f"exit {done.returncode}: {done.stderr.strip()[-300:]}", sets))
                continue
            verified = subprocess.run([args.saltbed, "verify", out], capture_output=True, text=True)
            if verified.returncode != 0:
                failures.append((k, f"verify: {verified.stderr.strip()}", sets))
            bad = sum(non_finite_fields(os.path.join(out, name))
                      for name in ("hops.csv", "collisions.csv"))
            if bad:
                failures.append((k, f"{bad} NaN or infinite fields", sets))
            with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
                summary = json.load(f)
            for outcome, count in summary["statistics"]["outcomes"].items():
                outcomes[outcome] = outcomes.get(outcome, 0) + count
                hops += count
            for reason, count in summary["statistics"]["reasons"].items():
                reasons[reason] = reasons.get(reason, 0) + count
            subprocess.run(["rm", "-rf", out], check=True)
    seconds = time.monotonic() - started

    print(f"{args.runs} runs of {args.trajectories} trajectories x {args.hops} hops, "
          f"seed {args.seed}: {hops} hops in {seconds:.0f} s")
    print("| outcome | hops |")
    print("|---|---|")
    for outcome in sorted(outcomes):
        print(f"| {outcome} | {outcomes[outcome]} |")
    print("| reason | hops |")
    print("|---|---|")
    for reason in sorted(reasons):
        print(f"| {reason} | {reasons[reason]} |")
    durations.sort(key=lambda d: d[0], reverse=True)
    print("slowest runs:")
    for seconds_of_run, k, values in durations[:3]:
        keys = ", ".join(f"{key} = {value}" for key, value in values.items())
        print(f"  run {k}: {seconds_of_run:.1f} s ({keys})")
    print(f"failures: {len(failures)}")
    for k, what, sets in failures:
        print(f"  run {k} (--seed {k}): {what}\n    {' '.join(sets)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
