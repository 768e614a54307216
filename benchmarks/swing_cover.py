"""Could the dense point field bound the swing? Random lattice edges, the swing from every start.

``python benchmarks/swing_cover.py [--edges N] [--seed S] WORLD [WORLD ...]`` (names of
``worlds/hard/``).

The point field (:mod:`~stairkit.planner.kernels.dense_field_points`) has the support
(foot f, yaw point, lattice point P) as its state: an edge P -> Q may be dropped by a swing
rule only if the swing to Q fails from **every** footstep R the swing foot can lift off
from, i.e. every lattice pose R of foot 1 - f from which P is a step (R1 at R, R2 and the
body volume of R -> P). This script samples edges P -> Q of the dense lattice (P and Q
lattice poses passing R1; Q one R2 step from P, snapped; R2 and the body of P -> Q pass;
four in five flat edges, |dz| < 5 cm, skipped: the stairs' edges first) and, for each,
every such R on the R2 grid of 2 cm and 0.1 rad (about 800 an edge), with the dense
lattice's own step test (:func:`~stairkit.planner.kernels.tree_edit.step_apex`: R2, the
body, then the swing). Prints per world: edges, how many have a swing failing from some
R, and from every R (what such a rule could drop).
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np

ROOT = Path(__file__).resolve().parents[1]

#: step_apex's code of a failed swing.
SWING_FAILS = -3.0


def cover(name: str, n_edges: int, seed: int) -> dict[str, float]:
    """Sample ``n_edges`` edges of world ``name`` and test every lift-off footstep R."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner.api import world_problem
    from stairkit.planner.kernels.dense_field_points import point_grid
    from stairkit.planner.kernels.requirements import LEFT, r1_footstep_ok
    from stairkit.planner.kernels.tree_edit import step_apex
    from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM as Q
    from stairkit.planner.offline.optimal_dense_kernel import YAW_QUANTUM as YQ
    from stairkit.planner.offline.rrtstar import search_inputs

    prepared = prepare_world(ROOT / "worlds" / "hard" / f"{name}.yaml")
    prob, _ = world_problem(prepared.world, prepared.robot, prepared.emap,
                            prepared.clearance)
    terrain, params = search_inputs(prob)
    h = prob.heights
    x0, y0 = prob.origin
    r2 = np.asarray(params.r2)
    hl, hw = prob.half_footprint
    px, py, cx, cy = point_grid(prob.origin, prob.resolution, h.shape, Q)
    rng = np.random.default_rng(seed)

    def grid_yaw(yaw: float) -> float:
        return round((((round(yaw / YQ) * YQ) + math.pi) % (2 * math.pi) - math.pi) / YQ) * YQ

    def pose(x: float, y: float, yaw: float) -> np.ndarray | None:
        """The lattice pose nearest (x, y), its map height, if R1 holds there."""
        i, j = int(round((y - py[0]) / Q)), int(round((x - px[0]) / Q))
        if not (0 <= i < len(py) and 0 <= j < len(px)):
            return None
        if not (0 <= cy[i] < h.shape[0] and 0 <= cx[j] < h.shape[1]):
            return None
        z = h[cy[i], cx[j]]
        s = np.array([px[j], py[i], z, grid_yaw(yaw)])
        if not np.isfinite(z) or not r1_footstep_ok(terrain.strict, x0, y0, prob.resolution,
                                                    s[0], s[1], s[2], s[3], hl, hw):
            return None
        return s

    def offset(s: np.ndarray, along: float, side: float) -> tuple[float, float]:
        c, sn = math.cos(s[3]), math.sin(s[3])
        return s[0] + c * along - sn * side, s[1] + sn * along + c * side

    alongs = np.arange(-r2[0], r2[1] + 1e-9, Q)
    sides = np.arange(r2[8] - r2[2], r2[8] + r2[3] + 1e-9, Q)
    turns = np.arange(-4, 5) * YQ
    edges = some = every = tried = 0
    lifts = []
    start = time.process_time()
    while edges < n_edges and tried < 200 * n_edges:
        tried += 1
        f = int(rng.integers(2))
        p = pose(float(rng.choice(px)), float(rng.choice(py)), float(rng.integers(-31, 32)) * YQ)
        if p is None:
            continue
        side = rng.uniform(r2[8] - r2[2], r2[8] + r2[3])
        qx, qy = offset(p, rng.uniform(-r2[0], r2[1]), -side if f == LEFT else side)
        q = pose(qx, qy, p[3] + rng.uniform(-r2[6], r2[7]))
        if q is None or step_apex(terrain.strict, terrain, params, q, p, f, q) < 0:
            continue  # R2 or the body of P -> Q (the swing from Q itself is free)
        if abs(q[2] - p[2]) < 0.05 and rng.uniform() < 0.8:
            continue
        edges += 1
        n_lift = n_fail = 0
        for turn in turns:
            for along in alongs:
                for lateral in sides:
                    yaw_r = p[3] - turn  # R of foot 1 - f, P its landing
                    sd = -lateral if (1 - f) == LEFT else lateral
                    c, sn = math.cos(yaw_r), math.sin(yaw_r)
                    r = pose(p[0] - (c * along - sn * sd), p[1] - (sn * along + c * sd), yaw_r)
                    if r is None or step_apex(terrain.strict, terrain, params, r, r, 1 - f,
                                              p) < 0:
                        continue
                    n_lift += 1
                    n_fail += step_apex(terrain.strict, terrain, params, r, p, f,
                                        q) == SWING_FAILS
        lifts.append(n_lift)
        some += n_fail > 0
        every += n_lift > 0 and n_fail == n_lift
    return {"edges": edges, "swing fails from some R": some, "from every R": every,
            "lift-offs per edge": float(np.mean(lifts)) if lifts else 0.0,
            "cpu_s": time.process_time() - start}


def main() -> None:
    """Parse the arguments and print one line per world."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="+", help="names of worlds/hard/")
    parser.add_argument("--edges", type=int, default=300, help="edges sampled per world")
    parser.add_argument("--seed", type=int, default=2, help="the sampler's seed")
    args = parser.parse_args()
    for name in args.worlds:
        out = cover(name, args.edges, args.seed)
        print(name, ", ".join(f"{k} {v:.1f}" if isinstance(v, float) else f"{k} {v}"
                              for k, v in out.items()), flush=True)


if __name__ == "__main__":
    main()
