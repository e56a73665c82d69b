<?xml version="1.0"?>
<!-- Made by scripts/make_data.py from exotica_satellite_dynamics_solver satellite.urdf.xacro (kinematics and inertia only).
     BSD-3-Clause, the EXOTica project (University of Edinburgh, University of Oxford). See data/README.md. -->
<robot name="satellite">
  <link name="base_link">
    <inertial>
      <mass value="5000" />
      <origin xyz="0 0 0" />
      <inertia ixx="12500" ixy="0.0" ixz="0.0" iyy="12500" iyz="0.0" izz="32000" />
    </inertial>
  </link>
  <link name="thruster_bot_0">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_0" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_0" />
    <origin xyz="0 0 -2.4" rpy="0 -3.1415 0" />
  </joint>
  <link name="thruster_bot_1">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_1" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_1" />
    <origin xyz="1.0 -1.2 -2" rpy="1.57 0 1.57" />
  </joint>
  <link name="thruster_bot_2">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_2" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_2" />
    <origin xyz="-1.0 1.2 -2" rpy="0 -1.57 0" />
  </joint>
  <link name="thruster_bot_3">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_3" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_3" />
    <origin xyz="0.9 1.4 -2" rpy="-1.57 0 0" />
  </joint>
  <link name="thruster_bot_4">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_4" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_4" />
    <origin xyz="-0.9 -1.4 -2" rpy="1.57 0 0" />
  </joint>
  <link name="thruster_bot_5">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_5" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_5" />
    <origin xyz="0.9 -1.4 -2" rpy="1.57 0 0" />
  </joint>
  <link name="thruster_bot_6">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_6" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_6" />
    <origin xyz="-0.9 1.4 -2" rpy="-1.57 0 0" />
  </joint>
  <link name="thruster_bot_7">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_7" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_7" />
    <origin xyz="1.0 1.2 -2" rpy="0 1.57 0" />
  </joint>
  <link name="thruster_bot_8">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_bot_8" type="fixed">
    <parent link="base_link" />
    <child link="thruster_bot_8" />
    <origin xyz="-1.0 -1.2 -2" rpy="0 -1.57 0" />
  </joint>
  <link name="thruster_top_0">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_0" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_0" />
    <origin xyz="0 0 1.7" rpy="0 0 0" />
  </joint>
  <link name="thruster_top_1">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_1" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_1" />
    <origin xyz="1.0 -1.2 1.5" rpy="1.57 0 1.57" />
  </joint>
  <link name="thruster_top_2">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_2" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_2" />
    <origin xyz="-1.0 1.2 1.5" rpy="0 -1.57 0" />
  </joint>
  <link name="thruster_top_3">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_3" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_3" />
    <origin xyz="0.9 1.4 1.5" rpy="-1.57 0 0" />
  </joint>
  <link name="thruster_top_4">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_4" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_4" />
    <origin xyz="-0.9 -1.4 1.5" rpy="1.57 0 0" />
  </joint>
  <link name="thruster_top_5">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_5" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_5" />
    <origin xyz="0.9 -1.4 1.5" rpy="1.57 0 0" />
  </joint>
  <link name="thruster_top_6">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_6" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_6" />
    <origin xyz="-0.9 1.4 1.5" rpy="-1.57 0 0" />
  </joint>
  <link name="thruster_top_7">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_7" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_7" />
    <origin xyz="1.0 1.2 1.5" rpy="0 1.57 0" />
  </joint>
  <link name="thruster_top_8">
    <inertial>
      <mass value="0.001" />
      <inertia ixx="1e-3" ixy="0.0" ixz="0.0" iyy="1e-3" iyz="0.0" izz="1e-3" />
    </inertial>
  </link>
  <joint name="base_to_thruster_top_8" type="fixed">
    <parent link="base_link" />
    <child link="thruster_top_8" />
    <origin xyz="-1.0 -1.2 1.5" rpy="0 -1.57 0" />
  </joint>
</robot>
