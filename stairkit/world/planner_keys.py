"""The one table of footstep planner keys (robot.yaml ``planner:`` and a world's ``planner:``).

A robot's ``planner`` section is read against :data:`PLANNER_KEYS`; a world's ``planner``
block may override the rows marked ``world=True`` and may add the world-only rows of
:data:`WORLD_PLANNER_KEYS` (a budget given as an iteration count). The ranges are the
documented ones (docs/formats.md): inputs outside them are refused at load time with the
file, line and key, before any map or tree is allocated. Adding a planner key is one row
here; :class:`stairkit.robot.PlannerParams` takes it as a field of the same name, or keeps
it (validated) in ``PlannerParams.extra`` when it has none.
"""

from __future__ import annotations

import math

from stairkit.world.keytable import (
    BOOL,
    CHOICE,
    CRITERION,
    INT64_MAX,
    INTEGER,
    NUMBER,
    NUMBERS,
    REQUIRED,
    SECTION,
    Key,
)

__all__ = ["PLANNER_KEYS", "WORLD_PLANNER_KEYS", "PRIMITIVE_KEYS", "NEIGHBOURHOODS",
           "SAMPLINGS", "PLANNER_PRESETS", "PAPER_PRESET", "DEFAULT_MAX_STATES",
           "MAX_APEX_COUNT", "MAX_PRIMITIVES", "world_override_keys", "preset_clashes"]

#: Neighbourhoods of choose-parent and rewire (docs/planner.md).
NEIGHBOURHOODS = ("reach", "relocation")
#: Where p_rand is sampled (docs/planner.md, "Sampling").
SAMPLINGS = ("extent", "walkable")
#: Planner presets (docs/planner.md, "Presets"): ``default`` keeps the robot file's
#: refinements, ``paper`` restores the paper's RRT* exactly.
PLANNER_PRESETS = ("default", "paper")
#: The paper's sampling and selection (§3.2.3) and its body cylinder B (§3.2.1, no body
#: volume stretched along the heading): the values the ``paper`` preset imposes.
#: Written once; stairkit.planner.offline.presets applies them.
PAPER_PRESET: dict[str, object] = {"goal_bias": 0.0, "sampling": "extent", "retire_after": 0,
                                   "field_bias": 0.0, "adjust_shift": 0.0,
                                   "keep_subtrees": False, "goal_margin": 0.0,
                                   "body_ahead": 0.0, "body_behind": 0.0}
#: Most stances the optimal planner stores before it stops (its memory bound).
DEFAULT_MAX_STATES = 4_000_000
#: Most apex heights tried per step, (h_max - h_min) / dh + 1.
MAX_APEX_COUNT = 1000
#: Most primitives in the catalogue (every combination of x, y, theta).
MAX_PRIMITIVES = 10_000

_M = 5.0  # largest kinematic bound or body size [m]

#: The catalogue U: every combination of x, y, theta, for right support.
PRIMITIVE_KEYS = (
    Key("x", NUMBERS, "longitudinal displacements [m]", low=-_M, high=_M, max_len=100),
    Key("y", NUMBERS, "lateral displacements [m]", low=-_M, high=_M, max_len=100),
    Key("theta", NUMBERS, "yaw displacements [rad]", low=-math.pi, high=math.pi, max_len=100),
)

#: Planner keys: robot.yaml's ``planner`` section; ``world=True``: a world may override.
PLANNER_KEYS = (
    Key("criterion", CRITERION, "a criterion (steps, height, clearance, weighted sum)",
        default="steps", world=True),
    Key("budget", NUMBER, "the time budget [s]", default=5.0, low=0.0, above=True,
        high=86400.0, world=True),
    Key("seed", INTEGER, "the random seed", default=0, low=0, high=INT64_MAX, world=True),
    Key("k_mu", NUMBER, "the angle weight of mu [m/rad]", low=0.0, high=100.0, world=True),
    Key("k_gamma", NUMBER, "the angle weight of gamma [m/rad]", low=0.0, high=100.0,
        world=True),
    Key("h_min", NUMBER, "the lowest swing apex [m]", low=0.0, above=True, high=2.0,
        world=True),
    Key("h_max", NUMBER, "the highest swing apex [m]", low=0.0, above=True, high=2.0,
        world=True),
    Key("dh", NUMBER, "the apex increment [m]", low=1e-3, high=2.0, world=True),
    Key("dx_minus", NUMBER, "R2 Delta_x^- [m]", low=0.0, high=_M, world=True),
    Key("dx_plus", NUMBER, "R2 Delta_x^+ [m]", low=0.0, high=_M, world=True),
    Key("dy_minus", NUMBER, "R2 Delta_y^- [m]", low=0.0, high=_M, world=True),
    Key("dy_plus", NUMBER, "R2 Delta_y^+ [m]", low=0.0, high=_M, world=True),
    Key("dz_minus", NUMBER, "R2 Delta_z^- [m]", low=0.0, high=_M, world=True),
    Key("dz_plus", NUMBER, "R2 Delta_z^+ [m]", low=0.0, high=_M, world=True),
    Key("dtheta_minus", NUMBER, "R2 yaw bound [rad]", low=0.0, high=math.pi, world=True),
    Key("dtheta_plus", NUMBER, "R2 yaw bound [rad]", low=0.0, high=math.pi, world=True),
    Key("ell", NUMBER, "the nominal distance between the feet [m]", low=0.0, above=True,
        high=_M, world=True),
    Key("z_b", NUMBER, "the body cylinder offset [m]", low=0.0, above=True, high=_M,
        world=True),
    Key("h_b", NUMBER, "the body cylinder height [m]", low=0.0, above=True, high=_M,
        world=True),
    Key("r_b", NUMBER, "the body cylinder radius [m]", low=0.0, above=True, high=_M,
        world=True),
    Key("body_ahead", NUMBER, "how far R3's body volume reaches ahead of the stance "
        "midpoint beyond r_b, along the stance heading [m] (0: the paper's cylinder; "
        "the bundled robots set 0.15, --preset paper 0)",
        default=0.0, low=0.0, high=_M, world=True),
    Key("body_behind", NUMBER, "how far R3's body volume reaches behind the stance "
        "midpoint beyond r_b [m] (0: the paper's cylinder; the bundled robots set 0.09, "
        "--preset paper 0)", default=0.0, low=0.0, high=_M,
        world=True),
    Key("footprint_margin", NUMBER, "the R1 margin around the sole [m]", low=0.0, high=0.5,
        world=True),
    Key("r_neigh", NUMBER, "the neighbourhood radius of gamma [m]", default=0.15, low=0.0,
        above=True, high=10.0, world=True),
    Key("neighbourhood", CHOICE, " or ".join(NEIGHBOURHOODS), default="reach",
        choices=NEIGHBOURHOODS, world=True),
    Key("sampling", CHOICE, " or ".join(SAMPLINGS), default="extent", choices=SAMPLINGS,
        world=True),
    Key("goal_bias", NUMBER, "the goal sampling probability", default=0.0, low=0.0,
        high=0.999, world=True),
    Key("retire_after", INTEGER, "failed expansions that retire a vertex (0: never)",
        default=0, low=0, high=10**9, world=True),
    Key("field_bias", NUMBER, "the probability of field-guided sampling", default=0.0,
        low=0.0, high=0.999, world=True),
    Key("field_spread", NUMBER, "the mean extra levels of field-guided sampling",
        default=0.0, low=0.0, high=1000.0, world=True),
    Key("adjust_shift", NUMBER, "the largest shift of a footstep adjusted onto a patch [m]",
        default=0.0, low=0.0, high=0.5, world=True),
    Key("adjust_turn", NUMBER, "the largest turn of a footstep adjusted onto a patch [rad]",
        default=0.0, low=0.0, high=1.0, world=True),
    Key("field_k_mu", NUMBER, "the angle weight of mu for field-guided samples [m/rad]",
        default=0.0, low=0.0, high=100.0, world=True),
    Key("goal_margin", NUMBER, "how far inside the goal disc the last footstep lands [m]",
        default=0.0, low=0.0, high=1.0, world=True),
    Key("preset", CHOICE, " or ".join(PLANNER_PRESETS), default="default",
        choices=PLANNER_PRESETS, world=True),
    Key("max_states", INTEGER, "the optimal planner's memory bound (stances)",
        default=DEFAULT_MAX_STATES, low=1, high=10**9, world=True),
    Key("primitives", SECTION, "the catalogue: a mapping with x, y, theta", default=REQUIRED,
        table=PRIMITIVE_KEYS, world=True),
)

#: Keys a world's ``planner`` block accepts besides the overridable rows of PLANNER_KEYS.
WORLD_PLANNER_KEYS = (
    Key("iterations", INTEGER, "a positive integer (iterations instead of a budget)", low=1,
        high=10**9),
    # Not a robot key, so that the robot's planner section (and a campaign's robot_key)
    # stays as it was: absent means 1.
    Key("optimal_weight", NUMBER, "the optimal planner's suboptimality bound w (1: the fewest "
        "steps; w > 1: weighted A*, at most w times them)", low=1.0, high=10.0),
    # The optimal planner's lattice (stairkit/planner/offline/optimal.py): absent means
    # dense (planner23; catalogue before).
    Key("optimal_lattice", CHOICE, "dense or catalogue (the optimal planner's lattice)",
        choices=("dense", "catalogue")),
    # The seed of RRT* (stairkit/planner/offline/seeding.py): world-only for the same
    # reason; absent means the defaults there (20 000, 6, 0.7, stances).
    Key("seed_expansions", INTEGER, "the seed search's most expansions (0: no seed)", low=0,
        high=10**9),
    Key("seed_weight", NUMBER, "the seed search's weight w (queue order g + w h)", low=1.0,
        high=10.0),
    Key("seed_share", NUMBER, "the share of the budget the seed search may use", low=0.0,
        high=1.0),
    Key("seed_search", CHOICE, "stances or lattice (the seed's search)",
        choices=("stances", "lattice")),
    # Rewire without footnote 8's removals (stairkit/planner/kernels/tree_edit.py): absent
    # means true with field-guided sampling (field_bias > 0), false without (the paper).
    Key("keep_subtrees", BOOL, "true or false (a rewire never removes a subtree)"),
)


def world_override_keys() -> tuple[Key, ...]:
    """Every key a world's ``planner`` block accepts."""
    return tuple(k for k in PLANNER_KEYS if k.world) + WORLD_PLANNER_KEYS


def preset_clashes(block: object) -> list[str]:
    """Keys of a raw ``planner`` mapping that ``preset: paper`` beside them would override."""
    if not isinstance(block, dict) or block.get("preset") != "paper":
        return []
    return [key for key in PAPER_PRESET if key in block]
