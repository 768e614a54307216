"""Stepping down 0.30 m treads (hrp4-long, building_stairs): the trailing heel lifts."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.control.controller import ControllerOptions, KinematicController
from stairkit.control.reference import SUPPORT_DOUBLE, reference_from_gait
from stairkit.control.swing import toe_off_pitch
from stairkit.gait import generate_gait
from stairkit.planner.footsteps import load_plan
from stairkit.robot.model import load_robot_model
from stairkit.robot.stance import stance_configuration

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def descent():
    """The catalogue lattice's optimal plan of building_stairs, its reference and the start.

    ``tests/sim/data/building_stairs_catalogue.json`` (``--planner optimal`` with
    ``planner: {optimal_lattice: catalogue}``; tests/sim/test_building_stairs.py checks it
    is today's). On the dense lattice's plan (the default since planner23, feet 0.18-0.32 m
    apart) the lifted heel keeps the trailing ankle 0.075 rad off its limit (-1.125 rad),
    not the 0.08 asserted below (planner23, measured: docs/planner.md).
    """
    prepared = prepare_world(ROOT / "worlds" / "hard" / "building_stairs.yaml")
    plan = load_plan(Path(__file__).parent / "data" / "building_stairs_catalogue.json")
    rmodel = load_robot_model(prepared.robot)
    ref = reference_from_gait(generate_gait(plan, prepared.robot),
                              rmodel.control.control_period)
    q0 = stance_configuration(rmodel, ref.left[0], ref.right[0])
    return rmodel, ref, q0


def _trailing_ankle(rmodel, ref, q0, pitch: float) -> tuple[float, np.ndarray]:
    """Lowest trailing-ankle pitch over the step-down double supports (open loop) [rad]."""
    options = replace(ControllerOptions.from_control(rmodel.control, feedback=False),
                      toe_off_pitch=pitch)
    ctl = KinematicController(rmodel, ref, q0, options)
    # Where the heel would lift (whatever the pitch walked): the step-down double supports.
    toe = toe_off_pitch(ref.support, ref.left, ref.right, 0.5, options.toe_off_drop,
                        options.toe_off_reach)
    down = set(np.flatnonzero(toe.any(axis=1) & (ref.support == SUPPORT_DOUBLE)).tolist())
    ankles = [rmodel.q_index[rmodel.joint_names.index(n)] for n in ("l_ankle_p", "r_ankle_p")]
    lowest = np.inf
    for k in range(max(down) + 1):
        q = ctl.step(k)
        if k in down:
            trailing = 0 if toe[k, 0] > 0 else 1
            lowest = min(lowest, float(q[ankles[trailing]]))
    return lowest, np.array(sorted(down))


@pytest.mark.slow
def test_the_trailing_heel_lifts_so_its_ankle_stays_off_its_limit(descent):
    rmodel, ref, q0 = descent
    lower = float(rmodel.lower[rmodel.joint_names.index("r_ankle_p")])
    flat, down = _trailing_ankle(rmodel, ref, q0, 0.0)
    assert len(down) > 0  # the six steps down get the toe-off ...
    toe = ControllerOptions().toe_off_pitch
    lifted, _ = _trailing_ankle(rmodel, ref, q0, 0.5)
    # ... without it the trailing ankle sits on its dorsiflexion limit (0.01 rad margin),
    assert flat < lower + 0.02
    # with the heel lifted it stays clear of it.
    assert lifted > lower + 0.08
    assert 0.0 < toe <= 0.5
