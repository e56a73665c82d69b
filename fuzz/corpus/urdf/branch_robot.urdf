<?xml version="1.0"?>
<!-- JetDDP's small test robot: a floating base with a torso branch (revolute waist,
     prismatic lift, revolute shoulder, continuous wrist, fixed hand) and a foot branch
     (fixed). Hand-checkable poses; used by the unit tests and examples/kinematic_tree_reach.cpp.
     Lengths in m, angles in rad. -->
<robot name="branch_robot">
  <link name="base"/>
  <link name="torso"/>
  <link name="chest"/>
  <link name="arm"/>
  <link name="forearm"/>
  <link name="hand"/>
  <link name="foot"/>

  <joint name="waist" type="revolute">
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base"/>
    <child link="torso"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="2"/>
  </joint>
  <joint name="lift" type="prismatic">
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="torso"/>
    <child link="chest"/>
    <limit lower="0" upper="0.3" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 -0.2 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="chest"/>
    <child link="arm"/>
    <limit lower="-2" upper="2" effort="100" velocity="2"/>
  </joint>
  <joint name="wrist" type="continuous">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <parent link="arm"/>
    <child link="forearm"/>
  </joint>
  <joint name="hand_mount" type="fixed">
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
    <parent link="forearm"/>
    <child link="hand"/>
  </joint>
  <joint name="foot_mount" type="fixed">
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="foot"/>
  </joint>
</robot>
