<?xml version="1.0"?>
<!-- A test arm with the numbers of an exported humanoid arm (issue #12: Romeo's and EVE r3's
     left arms made dyngen emit constants float cannot hold, 3.9e39, different on every run):
     rpy of 1.5708 that is not pi/2 (cos = -3.67e-6, kept exact, so rotations are nearly but
     not exactly orthogonal and leave tiny residues in exact arithmetic) mixed with small
     angles of 15 digits, and lengths, masses and inertias that went through float on export
     (0.0980000019073486). Before the normal form (generator/normal_form.cpp), its float
     Lagrange-Euler failed with "internal error: constant 1.61e+48 cannot be printed as a
     finite float" (3.07e+48 on the next run). dyngen's own file. -->
<robot name="awkward-arm">
  <link name="torso"/>
  <link name="shoulder">
    <inertial><origin xyz="-0.0016500000143423676 -0.02582000009715557 1.2199999764561653e-05" rpy="0 0 0"/>
      <mass value="0.09304000437259674"/>
      <inertia ixx="8.428612508578226e-05" ixy="-2.01292002748e-06" ixz="1.91989997684e-07"
               iyy="1.4576600422151387e-05" iyz="-1.0429300103e-06" izz="8.0928100610617548e-05"/></inertial>
  </link>
  <link name="biceps">
    <inertial><origin xyz="0.020739999786019325 0.0024999999441206455 -0.001019999966956675" rpy="0 0 0"/>
      <mass value="0.15777000784873962"/>
      <inertia ixx="9.3725498299e-05" ixy="-8.35300036851e-06" ixz="-5.24210009034e-06"
               iyy="0.00037806498585268855" iyz="1.5498699576e-06" izz="0.000363869994180277"/></inertial>
  </link>
  <link name="elbow">
    <inertial><origin xyz="-0.02574000018835068 0.0 0.00024999999441206455" rpy="0 0 0"/>
      <mass value="0.06483000516891479"/>
      <inertia ixx="5.5976398964e-06" ixy="0" ixz="-1.09229998e-07"
               iyy="7.5871002e-05" iyz="0" izz="7.4585402e-05"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.025460000336170197 0.002570000011473894 0.0009299999801442027" rpy="0 0 0"/>
      <mass value="0.07761000096797943"/>
      <inertia ixx="2.5332699e-05" ixy="2.3170001e-06" ixz="-6.1749999e-07"
               iyy="8.9444502e-05" iyz="1.7709999e-07" izz="8.7473002e-05"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="0.034400001168251038 -0.00066000001941993833 -0.0010800000233575702" rpy="0 0 0"/>
      <mass value="0.18532999753952026"/>
      <inertia ixx="6.8667602e-05" ixy="1.5034800e-06" ixz="-6.9932900e-07"
               iyy="0.00035324500640854239" iyz="-1.1053800e-07" izz="0.00031358699197880924"/></inertial>
  </link>
  <link name="hand">
    <inertial><origin xyz="0.0196000002324581 -0.00152000004891306 0.00101000000722706" rpy="0 0 0"/>
      <mass value="0.09003999829292297"/>
      <inertia ixx="1.9021e-05" ixy="-1.1e-07" ixz="4.2e-08"
               iyy="3.6102e-05" iyz="-2.1e-08" izz="3.3417e-05"/></inertial>
  </link>
  <joint name="shoulder_pitch" type="revolute"><parent link="torso"/><child link="shoulder"/>
    <origin xyz="0 0.0980000019073486 0.100000001490116" rpy="1.5708 0.0872664600610733 -1.5708"/><axis xyz="0 1 0"/>
    <limit effort="10" velocity="5" lower="-2.0857" upper="2.0857"/></joint>
  <joint name="shoulder_roll" type="revolute"><parent link="shoulder"/><child link="biceps"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 0.174532920122147"/><axis xyz="0 0 1"/>
    <limit effort="10" velocity="5" lower="-0.3142" upper="1.3265"/></joint>
  <joint name="elbow_yaw" type="revolute"><parent link="biceps"/><child link="elbow"/>
    <origin xyz="0.105000004172325 0.0149999996647239 0" rpy="1.5708 -0.0872664600610733 0"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="5" lower="-2.0857" upper="2.0857"/></joint>
  <joint name="elbow_roll" type="revolute"><parent link="elbow"/><child link="forearm"/>
    <origin xyz="0 0 0" rpy="0 1.5708 0.261799395084381"/><axis xyz="0 0 1"/>
    <limit effort="10" velocity="5" lower="-1.5446" upper="-0.0349"/></joint>
  <joint name="wrist_yaw" type="revolute"><parent link="forearm"/><child link="wrist"/>
    <origin xyz="0.0550000071525574 0 0" rpy="-1.5708 0.0523598790168762 1.5708"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="5" lower="-1.8238" upper="1.8238"/></joint>
  <joint name="wrist_pitch" type="revolute"><parent link="wrist"/><child link="hand"/>
    <origin xyz="0.0577899999916554 0 -0.0123100001364946" rpy="1.5708 0 -0.0872664600610733"/><axis xyz="0 1 0"/>
    <limit effort="10" velocity="5" lower="-1.5" upper="1.5"/></joint>
</robot>
