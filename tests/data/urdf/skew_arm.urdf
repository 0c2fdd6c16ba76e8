<?xml version="1.0"?>
<!-- A test arm for what the UR5 and the Panda do not have: axes in no particular direction and
     not of unit length, generic rpy origins, inertials rotated off their link frames, a prismatic
     joint mid-chain, a fixed joint between two moving ones, and a revolute side branch to lock. -->
<robot name="skew-arm">
  <link name="world"/>
  <link name="l1">
    <inertial><origin xyz="0.05 -0.02 0.1" rpy="0.3 -0.2 0.7"/><mass value="2.5"/>
      <inertia ixx="0.02" iyy="0.03" izz="0.015" ixy="0.002" ixz="-0.001" iyz="0.0015"/></inertial>
  </link>
  <link name="l2">
    <inertial><origin xyz="0.2 0.01 -0.03" rpy="-0.4 0.9 0.1"/><mass value="1.7"/>
      <inertia ixx="0.012" iyy="0.04" izz="0.035" ixy="-0.001" ixz="0.003" iyz="0.0"/></inertial>
  </link>
  <link name="bracket">
    <inertial><origin xyz="0.02 0.0 0.04" rpy="0 0 0.5"/><mass value="0.4"/>
      <inertia ixx="0.001" iyy="0.0015" izz="0.0012" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="slider">
    <inertial><origin xyz="0.0 0.03 0.08" rpy="1.1 0 -0.3"/><mass value="0.9"/>
      <inertia ixx="0.004" iyy="0.005" izz="0.002" ixy="0.0005" ixz="0" iyz="-0.0003"/></inertial>
  </link>
  <link name="l4">
    <inertial><origin xyz="0.01 0.02 0.03" rpy="0.2 0.3 0.4"/><mass value="0.6"/>
      <inertia ixx="0.002" iyy="0.0025" izz="0.0018" ixy="0.0001" ixz="0.0002" iyz="0.0001"/></inertial>
  </link>
  <link name="side">
    <inertial><origin xyz="0.0 0.05 0.0" rpy="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0005" iyy="0.0004" izz="0.0006" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="world"/><child link="l1"/>
    <origin xyz="0.1 0.0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0.3 -0.2 0.9"/><dynamics damping="0.1"/>
    <limit effort="10" velocity="1" lower="-3" upper="3"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.0 0.12 0.25" rpy="-0.5 0.0 1.2"/><axis xyz="2 0 0"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="bracket"/>
    <origin xyz="0.35 0.0 0.0" rpy="0 0.6 0"/></joint>
  <joint name="j3" type="prismatic"><parent link="bracket"/><child link="slider"/>
    <origin xyz="0.0 0.0 0.05" rpy="0.2 -0.1 0"/><axis xyz="0 -1 1"/><dynamics damping="0.5"/>
    <limit effort="10" velocity="1" lower="-0.2" upper="0.2"/></joint>
  <joint name="j4" type="revolute"><parent link="slider"/><child link="l4"/>
    <origin xyz="0.0 0.1 0.1" rpy="0 0 -0.8"/><axis xyz="0 0 -1"/>
    <limit effort="10" velocity="1" lower="-3" upper="3"/></joint>
  <joint name="side_joint" type="revolute"><parent link="l2"/><child link="side"/>
    <origin xyz="0.1 0.05 0.0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="1" lower="-3" upper="3"/></joint>
</robot>
