# HRP-4-like humanoid: every robot-specific number of stairkit lives here.
# Paper: Cipriano et al., "Humanoid motion generation in a world of stairs" (RAS 2023).
# Units: metres, seconds, radians, kilograms.
format: stairkit.robot/1
name: hrp4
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
  dx_minus: 0.08               # R2, eq. (1)-(3)
  dx_plus: 0.24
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
  # Field-guided sampling (docs/planner.md, "Field-guided sampling"); field_bias: 0 is the
  # paper's sampling.
  field_bias: 0.8              # probability of drawing p_rand just beyond the tree's frontier
  field_spread: 2.0            # mean extra levels of that draw
  field_k_mu: 0.0              # angle weight of mu selecting v_near for that draw [m/rad]
  # Footstep adjustment (docs/planner.md): a candidate failing R1 slides onto one patch,
  # within R2; adjust_shift: 0 is the paper's catalogue-only expansion.
  adjust_shift: 0.06           # largest shift along or across the sole [m]
  adjust_turn: 0.2             # largest turn [rad]
  # Goal margin (docs/planner.md): the last footstep lands this far inside the goal disc,
  # the walk's landing tolerance (issue 9: 1.5 cm), so the walked sole ends in the goal.
  goal_margin: 0.015           # [m]; 0 is the paper's goal test
  primitives:                  # catalogue U: every combination, for right support (mirrored for left)
    x: [-0.08, 0.00, 0.08, 0.16, 0.20]
    y: [0.20, 0.30]
    theta: [0.00, 0.40]

gait:                          # paper §3.5
  eta: 3.6                     # [1/s]; g/eta^2 = 0.757 m CoM height above the ZMP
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
  # Nominal walking posture (knees bent): CoM g/eta^2 = 0.757 m above the soles.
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
    # The measured CoM trails its reference by this much (benchmarks/com_lag.py: the delay
    # of least rms, open loop; the robust suite's flat, rises and stones walks, seeds 0 and
    # 1: 40 ms each): the closed-loop IS-MPC trusts the measured state with this time
    # constant, 0.01 / (0.01 + 0.04) = 0.2 per tick (sim.mpc_loop.estimate_gain).
    com_lag: 0.04              # [s]
  toe_off:                     # trailing heel lift after a long step down (docs/simulation.md)
    pitch: 0.3                 # heel lift about the toe edge over the double support [rad]; 0: off
    drop: 0.10                 # trailing footstep at least this much above the leading one [m]
    reach: 0.26                # ... and at least this far behind it along its sole [m]
                               # (never lifts here: reach is longer than the catalogue's 0.20 m steps)
  compliance:                  # sole force control in closed loop (stairkit/control/compliance.py)
    # Off here. hrp4-long's force difference gain (2e-4 m/(s N), same legs and servos)
    # lands the robust suite's walks better (0.0074 / 0.0073 m open / closed against
    # 0.0089 / 0.0080, 0 falls, pushes 100 N) but a 140 N lateral push in a swing on 0.16 m
    # terraces then tips the robot (tests/sim/test_falls.py; off: it stands, 160 N tips).
    dfz_admittance: 0.0        # [m/(s N)]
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
  body_reach: 0.0              # 0: the paper's R3; the walking robot's measured reach is 0.34 m (max 0.338, stairkit.sim.online.reach):
                               # known obstacles are then grown by body_reach - r_b = 0.09 m, but online_door paces (docs/online.md)
  adjust_shift: 0.06           # on-line footstep adjustment's largest shift [m] (0: none; 0.06 climbs the staircases; online_door needs the viewing stance with it: docs/online.md)
  apex_margin: 0.02            # added to the apex of a planned swing that clears something (riser edges: docs/online.md, "Swing clearance") [m]
  fallback_repeats: 2          # fallbacks in a row before the robot stops at its subgoal
  standstill_budget: 30.0      # longest unlimited-budget search while standing still [s]
  frontier_views: 3            # views from close by after which unknown frontier ground leaves V_fron (blind zone: docs/online.md)
  view_radius: 1.0             # counted frontier ground lies this close to the stance [m]
  view_distance: 0.5           # blind zone: unobservable ground is viewed from a stance this far from it [m] (0: never; docs/online.md)
  edge_cells: 0                # a known footstep's footprint keeps this many cells from the top of a level change (the nosing's smear) [cells]; 1 stops the climb of 0.30 m treads (docs/online.md, "Edge cells")
  volume_unknown_free: false   # true: R3's volume beyond B reads unknown cells as free on-line, the next step's whole volume strict (the blind zone; measured mixed: docs/online.md)
  cost_to_go: line             # g of eq. (24) for V_fron: line (the straight line to the goal, the paper's) or field (the map's cost-to-go field, unseen ground free but seen faces and cells viewed without being mapped; docs/online.md)
  keep_margin: 1.0             # the previous subgoal stays unless another frontier vertex is this many steps cheaper by eq. (24) (0: none; docs/online.md, "Retrieval")
  to_go_weight: 1.0            # factor on g(v) of eq. (24) for V_fron (1: the paper's; docs/online.md, "Retrieval")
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
