#!/usr/bin/python3
"""Checks that bench/peer_scipy.py has saltbed's physics where the two can be
compared exactly, against what the saltbed binary prints:

- u* (Shields, van Rijn) and the settling velocity (Yen drag against the
  submerged weight): summary.json of a one-hop `saltbed run`, to 1e-12;
- the impulse law (eqs. 7-11), stick and slip: `saltbed collide`, to 1e-12;
- the bed rules: every sphere of `saltbed bed` passes the peer's rules (eq. 2
  and Fig. 5) given the spheres before it, at the same x to 1e-12 d;
- the flight (law of the wall in the transitional regime, drag, lift, added
  mass, weight): hop 0 of a `saltbed run` at tolerance 1e-12, from the start
  state to its first impact, against the peer's rhs integrated by DOP853 at
  1e-13; to 1e-8 (the integrators' error, not the physics, sets this bound;
  no saltbed command prints u(y) itself).

    tests/peer/check_peer_physics.py SALTBED_BINARY

Exits 0 when every check passes, 1 otherwise, 2 on bad usage.
"""

import csv
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "bench"))
import peer_scipy as peer  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

failures = []


def close(name, got, want, rel):
    bad = not abs(got - want) <= rel * max(abs(want), 1e-300)
    print(f"{'FAIL' if bad else 'ok  '} {name}: peer {got!r}, saltbed {want!r}")
    if bad:
        failures.append(name)


def check_run(saltbed, work):
    scene = os.path.join(ROOT, "assets", "scenes", "default.toml")
    out = os.path.join(work, "run")
    subprocess.run([saltbed, "run", scene, "--threads", "1", "--trajectories", "1", "--hops", "1",
                    "--set", "numerics.tolerance=1e-12", "--out", out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    close("shear velocity u*", peer.U_STAR, summary["shear_velocity"], 1e-12)
    close("settling velocity", peer.settling_velocity(), summary["settling_velocity"], 1e-12)
    with open(os.path.join(out, "collisions.csv"), newline="") as f:
        first = next(csv.DictReader(f))
    t = float(first["time"])
    q0 = (0.0, peer.START[0] / peer.D, peer.START[1] / peer.U_STAR, peer.START[2] / peer.U_STAR,
          0.0)
    sol = solve_ivp(peer.rhs, (0.0, t), q0, method="DOP853", rtol=1e-13, atol=1e-13,
                    args=(0.0,))
    x, y, u, v = (sol.y[k, -1] for k in range(4))
    close("flight to the first impact: x", x * peer.D, float(first["x"]), 1e-8)
    close("flight to the first impact: y", y * peer.D, float(first["y"]), 1e-8)
    close("flight to the first impact: vx", u * peer.U_STAR, float(first["vx_before"]), 1e-8)
    close("flight to the first impact: vy", v * peer.U_STAR, float(first["vy_before"]), 1e-8)


IMPACTS = [  # grain x, y, r; bed x, y, r; vx, vy; omega (SI)
    ((0.0003, 0.0007, 0.00025), (0.0, 0.0003, 0.00025), (-0.2, -0.1), 5.0),   # stick
    ((-0.0003, 0.0007, 0.00025), (0.0, 0.0003, 0.00025), (0.3, -0.05), 0.0),  # slip
    ((0.0, 0.0006, 0.00025), (0.0, 0.0001, 0.00025), (0.25, -0.08), -150.0),  # flat
    ((-0.0004, 0.00049, 0.0002), (0.0, 0.00019, 0.0003), (0.18, -0.12), 300.0),
]


def check_collide(saltbed):
    for k, (grain, bed, vel, omega) in enumerate(IMPACTS):
        text = subprocess.run([saltbed, "collide", "--particle", ",".join(map(repr, grain)),
                               "--bed", ",".join(map(repr, bed)),
                               "--velocity", ",".join(map(repr, vel)), "--omega", repr(omega)],
                              check=True, capture_output=True, text=True).stdout
        want = json.loads(text)
        got = peer.impact(grain[:2], vel, omega, bed, r=grain[2])
        if got["mode"] != want["mode"]:
            failures.append(f"impact {k} mode")
        print(f"{'ok  ' if got['mode'] == want['mode'] else 'FAIL'} impact {k}: {got['mode']}")
        close(f"impact {k} vx", got["vx"], want["velocity"][0], 1e-12)
        close(f"impact {k} vy", got["vy"], want["velocity"][1], 1e-12)
        close(f"impact {k} omega", got["omega"], want["omega"], 1e-12)
        close(f"impact {k} alpha", got["alpha"], want["alpha"], 1e-12)
        close(f"impact {k} I_n", got["normal_impulse"], want["normal_impulse"], 1e-12)
        close(f"impact {k} I_tau", got["tangential_impulse"], want["tangential_impulse"], 1e-12)


def check_bed(saltbed, n=2000):
    text = subprocess.run([saltbed, "bed", "--sigma-r", repr(peer.SIGMA_R), "--particles", str(n),
                           "--seed", "7", "--mean-diameter", repr(peer.D_BED)],
                          check=True, capture_output=True, text=True).stdout
    spheres = [tuple(map(float, line.split(","))) for line in text.split()[1:]]
    bed = peer.Bed.__new__(peer.Bed)
    s = spheres[0]
    bed.window = [(s, [(s[0] - s[2], s[0] + s[2])])]
    worst, refused = 0.0, 0
    for s in spheres[1:]:
        kept = bed._test(s[1], s[2])
        if kept is None:
            refused += 1
            bed.window = [(s, [(s[0] - s[2], s[0] + s[2])])]  # go on from saltbed's sphere
            continue
        worst = max(worst, abs(kept[0][0] - s[0]) / peer.D_BED)
        bed.window = kept[1][:-1] + [(s, kept[1][-1][1])]  # saltbed's x from here on
    ok = refused == 0 and worst <= 1e-12
    print(f"{'ok  ' if ok else 'FAIL'} bed rules: {n - 1} saltbed spheres, {refused} refused "
          f"by the peer, largest eq. 2 difference {worst:.2e} d")
    if not ok:
        failures.append("bed rules")


def main():
    if len(sys.argv) != 2 or not os.access(sys.argv[1], os.X_OK):
        print("usage: check_peer_physics.py SALTBED_BINARY", file=sys.stderr)
        return 2
    saltbed = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        check_run(saltbed, work)
    check_collide(saltbed)
    check_bed(saltbed)
    print("all checks passed" if not failures else f"{len(failures)} checks failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
