<?xml version="1.0"?>
<!-- HRP-4-like humanoid (about 1.51 m, 39 kg) from primitive geometry only.
     Every link frame sits on its joint axis; all joints at zero: legs straight, arms down.
     Inertias are those of the link's single primitive (uniform density) about its centre.
     Sole frames l_sole / r_sole: sole centre on the bottom face, z up, x forward.
     head_camera: x forward (optical axis), z up. -->
<robot name="hrp4">
  <link name="base_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="10.5"/><inertia ixx="0.063" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.0728"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.16 0.24 0.12"/></geometry><material name="base_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.16 0.24 0.12"/></geometry></collision>
  </link>
  <link name="l_hip_y_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.4"/><inertia ixx="0.000243333" ixy="0" ixz="0" iyy="0.000243333" iyz="0" izz="0.00032"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry><material name="l_hip_y_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
  </link>
  <link name="l_hip_r_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.000294" ixy="0" ixz="0" iyy="0.000294" iyz="0" izz="0.000294"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry><material name="l_hip_r_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.16" rpy="0 0 0"/><mass value="2.2"/><inertia ixx="0.0151675" ixy="0" ixz="0" iyy="0.0151675" iyz="0" izz="0.0015884"/></inertial>
    <visual><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.038" length="0.28"/></geometry><material name="l_thigh_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.038" length="0.28"/></geometry></collision>
  </link>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.16" rpy="0 0 0"/><mass value="1.4"/><inertia ixx="0.00957542" ixy="0" ixz="0" iyy="0.00957542" iyz="0" izz="0.0008575"/></inertial>
    <visual><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.28"/></geometry><material name="l_shank_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.28"/></geometry></collision>
  </link>
  <link name="l_ankle_p_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="8.79167e-05" ixy="0" ixz="0" iyy="8.79167e-05" iyz="0" izz="0.0001225"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04"/></geometry><material name="l_ankle_p_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04"/></geometry></collision>
  </link>
  <link name="l_foot">
    <inertial><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.00118667" ixy="0" ixz="0" iyy="0.00422667" iyz="0" izz="0.00529333"/></inertial>
    <visual><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><geometry><box size="0.25 0.13 0.03"/></geometry><material name="l_foot_mat"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><geometry><box size="0.25 0.13 0.03"/></geometry></collision>
  </link>
  <link name="r_hip_y_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.4"/><inertia ixx="0.000243333" ixy="0" ixz="0" iyy="0.000243333" iyz="0" izz="0.00032"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry><material name="r_hip_y_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
  </link>
  <link name="r_hip_r_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.000294" ixy="0" ixz="0" iyy="0.000294" iyz="0" izz="0.000294"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry><material name="r_hip_r_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.16" rpy="0 0 0"/><mass value="2.2"/><inertia ixx="0.0151675" ixy="0" ixz="0" iyy="0.0151675" iyz="0" izz="0.0015884"/></inertial>
    <visual><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.038" length="0.28"/></geometry><material name="r_thigh_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.038" length="0.28"/></geometry></collision>
  </link>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.16" rpy="0 0 0"/><mass value="1.4"/><inertia ixx="0.00957542" ixy="0" ixz="0" iyy="0.00957542" iyz="0" izz="0.0008575"/></inertial>
    <visual><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.28"/></geometry><material name="r_shank_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.28"/></geometry></collision>
  </link>
  <link name="r_ankle_p_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="8.79167e-05" ixy="0" ixz="0" iyy="8.79167e-05" iyz="0" izz="0.0001225"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04"/></geometry><material name="r_ankle_p_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04"/></geometry></collision>
  </link>
  <link name="r_foot">
    <inertial><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.00118667" ixy="0" ixz="0" iyy="0.00422667" iyz="0" izz="0.00529333"/></inertial>
    <visual><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><geometry><box size="0.25 0.13 0.03"/></geometry><material name="r_foot_mat"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><origin xyz="0.04 0 -0.07" rpy="0 0 0"/><geometry><box size="0.25 0.13 0.03"/></geometry></collision>
  </link>
  <link name="waist_y_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.000379167" ixy="0" ixz="0" iyy="0.000379167" iyz="0" izz="0.000625"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry><material name="waist_y_link_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial><origin xyz="0 0 0.18" rpy="0 0 0"/><mass value="9.5"/><inertia ixx="0.101333" ixy="0" ixz="0" iyy="0.112733" iyz="0" izz="0.0519333"/></inertial>
    <visual><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><box size="0.2 0.16 0.32"/></geometry><material name="torso_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><box size="0.2 0.16 0.32"/></geometry></collision>
  </link>
  <link name="l_shoulder_p_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="l_shoulder_p_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="l_shoulder_r_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="l_shoulder_r_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.00509" ixy="0" ixz="0" iyy="0.00509" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.05 0.05 0.22"/></geometry><material name="l_upper_arm_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.05 0.05 0.22"/></geometry></collision>
  </link>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.13" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.003965" ixy="0" ixz="0" iyy="0.003965" iyz="0" izz="0.00025"/></inertial>
    <visual><origin xyz="0 0 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.24"/></geometry><material name="l_forearm_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.24"/></geometry></collision>
  </link>
  <link name="r_shoulder_p_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="r_shoulder_p_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="r_shoulder_r_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="r_shoulder_r_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.00509" ixy="0" ixz="0" iyy="0.00509" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.05 0.05 0.22"/></geometry><material name="r_upper_arm_mat"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.05 0.05 0.22"/></geometry></collision>
  </link>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.13" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.003965" ixy="0" ixz="0" iyy="0.003965" iyz="0" izz="0.00025"/></inertial>
    <visual><origin xyz="0 0 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.24"/></geometry><material name="r_forearm_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.24"/></geometry></collision>
  </link>
  <link name="neck_y_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="0.000135"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.05"/></geometry><material name="neck_y_link_mat"><color rgba="0.25 0.27 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.05"/></geometry></collision>
  </link>
  <link name="head">
    <inertial><origin xyz="0 0 0.11" rpy="0 0 0"/><mass value="1.8"/><inertia ixx="0.007938" ixy="0" ixz="0" iyy="0.007938" iyz="0" izz="0.007938"/></inertial>
    <visual><origin xyz="0 0 0.11" rpy="0 0 0"/><geometry><sphere radius="0.105"/></geometry><material name="head_mat"><color rgba="0.75 0.75 0.78 1"/></material></visual>
    <collision><origin xyz="0 0 0.11" rpy="0 0 0"/><geometry><sphere radius="0.105"/></geometry></collision>
  </link>
  <link name="l_sole"/>
  <link name="r_sole"/>
  <link name="head_camera"/>
  <joint name="l_hip_y" type="revolute">
    <parent link="base_link"/><child link="l_hip_y_link"/>
    <origin xyz="0 0.09 -0.08" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="6"/>
  </joint>
  <joint name="l_hip_r" type="revolute">
    <parent link="l_hip_y_link"/><child link="l_hip_r_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.6" effort="150" velocity="6"/>
  </joint>
  <joint name="l_hip_p" type="revolute">
    <parent link="l_hip_r_link"/><child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.8" effort="200" velocity="6"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="200" velocity="6"/>
  </joint>
  <joint name="l_ankle_p" type="revolute">
    <parent link="l_shank"/><child link="l_ankle_p_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1" effort="150" velocity="6"/>
  </joint>
  <joint name="l_ankle_r" type="revolute">
    <parent link="l_ankle_p_link"/><child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.4" effort="100" velocity="6"/>
  </joint>
  <joint name="r_hip_y" type="revolute">
    <parent link="base_link"/><child link="r_hip_y_link"/>
    <origin xyz="0 -0.09 -0.08" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="6"/>
  </joint>
  <joint name="r_hip_r" type="revolute">
    <parent link="r_hip_y_link"/><child link="r_hip_r_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.35" effort="150" velocity="6"/>
  </joint>
  <joint name="r_hip_p" type="revolute">
    <parent link="r_hip_r_link"/><child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.8" effort="200" velocity="6"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="200" velocity="6"/>
  </joint>
  <joint name="r_ankle_p" type="revolute">
    <parent link="r_shank"/><child link="r_ankle_p_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1" effort="150" velocity="6"/>
  </joint>
  <joint name="r_ankle_r" type="revolute">
    <parent link="r_ankle_p_link"/><child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.6" effort="100" velocity="6"/>
  </joint>
  <joint name="waist_y" type="revolute">
    <parent link="base_link"/><child link="waist_y_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="4"/>
  </joint>
  <joint name="waist_p" type="revolute">
    <parent link="waist_y_link"/><child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="1" effort="150" velocity="4"/>
  </joint>
  <joint name="l_shoulder_p" type="revolute">
    <parent link="torso"/><child link="l_shoulder_p_link"/>
    <origin xyz="0 0.12 0.28" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="40" velocity="6"/>
  </joint>
  <joint name="l_shoulder_r" type="revolute">
    <parent link="l_shoulder_p_link"/><child link="l_shoulder_r_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="2" effort="40" velocity="6"/>
  </joint>
  <joint name="l_shoulder_y" type="revolute">
    <parent link="l_shoulder_r_link"/><child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="6"/>
  </joint>
  <joint name="l_elbow_p" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0" effort="30" velocity="6"/>
  </joint>
  <joint name="r_shoulder_p" type="revolute">
    <parent link="torso"/><child link="r_shoulder_p_link"/>
    <origin xyz="0 -0.12 0.28" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="40" velocity="6"/>
  </joint>
  <joint name="r_shoulder_r" type="revolute">
    <parent link="r_shoulder_p_link"/><child link="r_shoulder_r_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="0.2" effort="40" velocity="6"/>
  </joint>
  <joint name="r_shoulder_y" type="revolute">
    <parent link="r_shoulder_r_link"/><child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="6"/>
  </joint>
  <joint name="r_elbow_p" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0" effort="30" velocity="6"/>
  </joint>
  <joint name="neck_y" type="revolute">
    <parent link="torso"/><child link="neck_y_link"/>
    <origin xyz="0 0 0.34" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="4"/>
  </joint>
  <joint name="neck_p" type="revolute">
    <parent link="neck_y_link"/><child link="head"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.8" effort="10" velocity="4"/>
  </joint>
  <joint name="l_sole_fixed" type="fixed">
    <parent link="l_foot"/><child link="l_sole"/>
    <origin xyz="0.04 0 -0.085" rpy="0 0 0"/>
  </joint>
  <joint name="r_sole_fixed" type="fixed">
    <parent link="r_foot"/><child link="r_sole"/>
    <origin xyz="0.04 0 -0.085" rpy="0 0 0"/>
  </joint>
  <joint name="head_camera_fixed" type="fixed">
    <parent link="head"/><child link="head_camera"/>
    <origin xyz="0.1 0 0.13" rpy="0 0 0"/>
  </joint>
</robot>
