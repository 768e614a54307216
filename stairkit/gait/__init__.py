"""3D IS-MPC gait generation (paper §3.3).

``Timeline`` (phases, moving box, feet) -> ``MpcSchedule`` (everything sampled once) ->
one QP per tick, solved by ``build_mpc``/``solve_mpc`` (cvxpy + Clarabel) or ``FastMpc``
(condensed dual active set) -> ``IsMpc`` (incremental) -> ``generate_gait`` (``Gait``).
"""

from stairkit.gait.balance import BalanceReport, check_balance, pyramid_margins
from stairkit.gait.gait import Gait, generate_gait
from stairkit.gait.ismpc import METHODS, IsMpc, MpcInput, MpcState
from stairkit.gait.model import LipModel, max_zmp_velocity
from stairkit.gait.mpc_cvxpy import CvxpyMpc, build_mpc, solve_mpc
from stairkit.gait.mpc_fast import FastMpc
from stairkit.gait.schedule import MpcSchedule, TickData
from stairkit.gait.timeline import Phase, Timeline, anglin

__all__ = [
    "BalanceReport", "CvxpyMpc", "FastMpc", "Gait",
    "IsMpc", "LipModel", "METHODS", "MpcInput", "MpcSchedule", "MpcState", "Phase", "TickData",
    "Timeline", "anglin", "build_mpc", "check_balance", "generate_gait", "max_zmp_velocity",
    "pyramid_margins", "solve_mpc",
]
