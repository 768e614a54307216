# HRP-4-like humanoid with a long-step catalogue for building stairs (issue 8, item 7).
# Same URDF as robots/hrp4 (a byte-identical copy: a robot folder is self-contained, its
# URDF may name no file outside it; tests/robot checks the copy); only the planner's catalogue and R2
# bounds differ. The widened limits are justified by the leg's kinematic reach measured with
# Pinocchio IK over the bounds: python benchmarks/ik_reach.py (docs/worlds.md, "What the
# robot can and cannot climb").
# Paper: Cipriano et al., "Humanoid motion generation in a world of stairs" (RAS 2023).
# Units: metres, seconds, radians, kilograms.
format: stairkit.robot/1
name: hrp4-long
description: HRP-4-like humanoid (about 1.51 m, 39 kg) built from primitive geometry
urdf: hrp4.urdf

feet:
  # sole rectangle (length along the foot's x, width along its y); HRP-4's published figure
  size: [0.25, 0.13]
  left_frame: l_sole           # URDF frame at the sole centre, z up, x forward
  right_frame: r_sole
camera:
  frame: head_camera           # optical frame on the head (x forward, z up convention of the URDF)

planner:                       # paper §3.2.4 unless noted
  criterion: steps             # steps | height | clearance (or a weighted combination, see docs)
  budget: 5.0                  # [s]
  seed: 0
  k_mu: 1.0
  k_gamma: 0.0
  h_min: 0.02                  # swing apex range [m]
  h_max: 0.24
  dh: 0.02
  dx_minus: 0.08               # R2, eq. (1)-(3); dx_plus widened for the 0.30 m primitive
  dx_plus: 0.32
  dy_minus: 0.07
  dy_plus: 0.07
  dz_minus: 0.16
  dz_plus: 0.16
  # The paper states 0.3 rad but its own catalogue turns by 0.4 rad, and it says the
  # catalogue satisfies R2 by construction: we keep the catalogue and widen the bound.
  dtheta_minus: 0.4
  dtheta_plus: 0.4
  ell: 0.25                    # nominal lateral distance between the feet [m]
  z_b: 0.3                     # body cylinder B: vertical offset, height, radius [m]
  h_b: 1.2
  r_b: 0.25
  # R3's body volume (docs/planner.md, "Body volume"): B stretched along the stance heading
  # (mean sole yaw) by body_ahead / body_behind beyond r_b; 0 and 0: the paper's cylinder.
  body_ahead: 0.15             # [m] measured need 0.147 (benchmarks/body_reach.py: the swing thigh on climbs)
  body_behind: 0.09            # [m] measured need 0.090; --preset paper sets both to 0 (docs/planner.md, "Body volume")
  footprint_margin: 0.01       # R1 enlarged footprint: added on every side of the sole [m]
  # Refinements of the paper's sampling and selection (docs/planner.md, "Sampling and
  # selection"); goal_bias: 0, sampling: extent, retire_after: 0 give the paper's planner.
  goal_bias: 0.05              # probability of sampling p_rand in the goal disc
  sampling: extent             # extent (uniform over the map) | walkable (footstep cells)
  retire_after: 15             # failed expansions after which a vertex is no longer selected
  # Field-guided sampling and footstep adjustment, as robots/hrp4 (docs/planner.md).
  field_bias: 0.8
  field_spread: 2.0
  field_k_mu: 0.0
  adjust_shift: 0.06
  adjust_turn: 0.2
  # Goal margin (docs/planner.md): the last footstep lands this far inside the goal disc,
  # the walk's landing tolerance (issue 9: 1.5 cm), so the walked sole ends in the goal.
  goal_margin: 0.015           # [m]; 0 is the paper's goal test
  primitives:                  # catalogue U: every combination, for right support (mirrored for left)
    x: [-0.08, 0.00, 0.08, 0.16, 0.24, 0.30]   # 0.30: one building tread per step
    y: [0.20, 0.30]
    theta: [0.00, 0.40]

gait:                          # paper §3.5
  # [1/s]; g/eta^2 = 0.735 m CoM height above the ZMP, lower than hrp4's 0.757 m: the stance
  # solver (CoM g/eta^2 above the mean sole height: where the gait's box stands at a
  # step-down touchdown) reaches every R2 corner at dx 0.30-0.32 m, dz +-0.16 m for CoM
  # heights 0.73-0.74 m only (0.72: one corner fails; 0.71 and below: steps down 0.30 m
  # fail at the ankle; 0.75 and above: steps up; benchmarks/ik_reach.py --scan-heights)
  eta: 3.6533
  gravity: 9.81
  single_support: 0.6          # T_ss [s]
  double_support: 0.4          # T_ds [s]
  box_size: [0.05, 0.05, 0.05] # moving box d~ [m]
  beta: 1000.0
  horizon: 100                 # C
  delta: 0.01                  # [s]
  initial_rest: 0.6            # standing still before the first slide of the box [s] (docs/gait.md)
  rest: 2.0                    # standing still after the last step [s]

control:                       # kinematic controller, actuators and simulation (docs/simulation.md)
  rate: 100.0                  # controller rate [Hz]
  physics_timestep: 0.002      # MuJoCo step [s] (500 Hz)
  # Nominal walking posture (knees bent): hrp4's, CoM 0.758 m above the soles; the CoM task
  # bends the knees further to this robot's g/eta^2 = 0.735 m.
  # Names without side apply to l_ and r_; roll/yaw values are mirrored for r_.
  nominal_posture:
    hip_p: -0.57
    knee: 1.14
    ankle_p: -0.57
    shoulder_p: 0.1
    shoulder_r: 0.0
    elbow_p: -0.6
  actuators:                   # position servos: gain kp [N m/rad], damping kv [N m s/rad],
    # rotor armature [kg m^2]; the first pattern matching a joint name (fnmatch) wins
    - {joints: "*_hip_*", kp: 5000.0, kv: 100.0, armature: 0.1}
    - {joints: "*_knee", kp: 5000.0, kv: 100.0, armature: 0.1}
    - {joints: "*_ankle_*", kp: 3000.0, kv: 60.0, armature: 0.1}
    - {joints: "waist_*", kp: 800.0, kv: 20.0, armature: 0.1}
    - {joints: "*", kp: 200.0, kv: 5.0, armature: 0.02}
  weights:                     # kinematic controller: task weights, DLS damping, gain [1/s]
    com: 10.0
    feet: 10.0
    torso: 1.0
    head: 0.1
    posture: 0.001
    posture_arms: 1.0          # arm joints (shoulders, elbows) hold the nominal posture
    damping: 0.0001
    gain: 20.0
  feedback:                    # closed loop on the measured robot (docs/simulation.md)
    zmp_gain: 5.0              # stabilizer: ZMP error -> CoM velocity [1/s]
    zmp_filter: 0.1            # low-pass time constant of the ZMP error [s]
    com_gain: 0.0              # weight of the measured CoM error
    swing_gain: 1.0            # weight of the measured swing-sole error (servo lag)
    head_pitch: 0.35           # head camera looks down ahead [rad]
    swing_clearance: 0.03      # extra swing apex: margin for the servo lag [m]
    # The measured CoM trails its reference by this much (benchmarks/com_lag.py --stairs:
    # the delay of least rms, open loop; building_stairs' three stored plans: 50 ms each):
    # the closed-loop IS-MPC trusts the measured state with this time constant,
    # 0.01 / (0.01 + 0.05) = 0.17 per tick (sim.mpc_loop.estimate_gain).
    com_lag: 0.05              # [s]
    # In closed-loop IS-MPC the stabilizer's CoM shift is re-planned from, not pulled back:
    # at the full zmp_gain the descents drift sideways (building_stairs' RRT* seed-2 plan:
    # CoM 4.7 cm rms off in a two-tread swing, tipped at 19.26 s at every dfz from 1e-4 to
    # 4e-4). Closed loop, by this scale (docs/simulation.md, "Gain margin"): 0 three of four
    # plans fall; 0.2 all walk; 0.4 all six walk at dfz 1e-4, 2e-4 and 4e-4; 0.5 1e-4
    # falls on two; 0.6 1e-4 falls on one. Open loop keeps zmp_gain (at 2.5 the optimal
    # plan tips at 8.5 s).
    closed_zmp_scale: 0.4
  toe_off:                     # trailing heel lift after a long step down (docs/simulation.md)
    # Measured on worlds/hard/building_stairs.yaml, physics, open loop (docs/simulation.md,
    # "Building stairs: descents"): in the double support before a swing down two treads,
    # the trailing ankle sits on its dorsiflexion limit (-1.2 rad), the lower front sole
    # unloads and the robot tips at lift-off. pitch 0.3 tipped on the 24-step RRT* plan
    # (footstep 19, its trailing sole 0.35 m behind and turned 0.4 rad); 0.4 and 0.5 walk
    # it. reach 0.26 left out a trailing sole 0.257 m behind (22-step plan, footstep 17:
    # its ankle on the limit, tipped at lift-off); 0.20 lifts it.
    pitch: 0.4                 # heel lift about the toe edge over the double support [rad]; 0: off
    drop: 0.10                 # trailing footstep at least this much above the leading one [m]
    reach: 0.20                # ... and at least this far behind it along its sole [m]
    # The trailing heel also lifts before a climbing swing when the ankle is out of the
    # leg's reach (control/leg_reach.py); with the sole force control every building_stairs
    # plan walks with it in both loops (docs/simulation.md, "Gain margin").
    climb: true
  compliance:                  # sole force control in closed loop (stairkit/control/compliance.py)
    # Foot force difference control (Kajita et al. 2010; Caron et al. 2019, whose HRP-4
    # used 1e-4): in the double support the soles' commanded heights move apart at
    # dfz_admittance x (measured - reference vertical-force difference), the over-loaded
    # sole up. Measured on building_stairs' three stored plans, both IS-MPC loops
    # (docs/simulation.md, "Sole force control"): at 0 the RRT* 22 and 24 plans fall in
    # closed loop, 1e-4 falls on RRT* 22 closed, 1.5e-4, 2e-4 and 3e-4 walk all six,
    # 2.5e-4 falls on RRT* 24 closed, 5e-4 and 1e-3 fall. Foot damping (cop_admittance
    # 0.003-0.01) and the horizontal admittance (1e-4) made walks fall: off.
    dfz_admittance: 2.0e-4     # [m/(s N)]
  fall:
    base_drop: 0.25            # base this much below its reference height [m]
    max_tilt: 0.8              # torso tilt from vertical [rad]
    landing_tolerance: 0.06    # landed sole farther than this from its footstep [m]
    contact_force: 40.0        # a non-sole geom bearing on the terrain harder than this [N]
  contact:                     # sole-terrain contact
    friction: 1.0
    solref: [0.008, 1.0]       # time constant [s], damping ratio
    solimp: [0.95, 0.99, 0.001]

online:                        # sensor-based planner, mapping and camera of §4 (docs/online.md)
  known_ratio: 0.9             # n-bar: a footstep's z is known when more of its cells are known
  height_tolerance: 0.02       # z-bar: R1 holds when every known height is this close to z [m]
  max_depth: 5                 # kappa-bar: depth bound of the updating traversal
  k_gamma: 1.0                 # k_gamma of eq. (4) inside the stance metric zeta, eq. (23)
  swing_tolerance: 0.005       # swing and body tests clear cells by their height less this [m] (map noise)
  fallback_repeats: 2          # fallbacks in a row before the robot stops at its subgoal
  standstill_budget: 30.0      # longest unlimited-budget search while standing still [s]
  known_radius: 0.6            # exogenous knowledge: map known this far around the start feet [m]
  camera:
    width: 240                 # depth image [px]
    height: 180
    far: 8.0                   # farthest depth kept [m]
    noise: [0.0012, 0.0019, 0.4]   # depth noise sigma = a + b (d - c)^2 [m] (Kinect-like)
    period: 0.25               # one depth image every this many seconds of walk [s]
    backend: auto              # auto | renderer (OpenGL, needs MUJOCO_GL=egl headless) | raycast (CPU)
  mapping:
    normal_min_z: 0.9          # keep points whose surface normal is this close to vertical
    min_points: 2              # fewest points of one image that make a cell measurement
    measurement_sigma: 0.002   # added to every cell measurement (sub-cell structure) [m]
    gate: 3.0                  # a measurement within this many sigmas is Kalman-fused
    outlier_count: 2           # lower outliers in a row that replace a cell (higher: at once)
    process_sigma: 0.0005      # added at each fusion: a cell never gets more certain [m]
    known_sigma: 0.01          # a cell is known to the planner when its sigma is at most this [m]
    forget_tolerance: 0.02     # a free ray this far below a stored height forgets it [m]
    spill_sigmas: 2.5          # a point is its cell's own this many horizontal sigmas from its border
    spill_tolerance: 0.02      # a cell without own points: its neighbours along the ray agree this well [m]
