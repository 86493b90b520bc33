<?xml version="1.0"?>
<!--
  2-DOF planar arm driven by two antagonistic cable pairs (cdm-console example plug-in).
  Frame: x horizontal (both links along +x at theta = 0), z up; the joints turn about +y
  (a positive angle turns +x toward -z, so a positive angle lowers the link).
  Each joint carries a pulley of radius r_j (robot.yaml); its motor drum sits on the link before it
  (motor 1 on the base behind the shoulder, motor 2 on the upper arm), so the two pairs do not couple.
  The inertias here are the plant's truth; the controller knows only robot.yaml's nominal masses.
-->
<robot name="planar_arm">
  <material name="frame"><color rgba="0.55 0.57 0.62 1"/></material>
  <material name="link"><color rgba="0.20 0.45 0.80 1"/></material>
  <material name="pulley"><color rgba="0.85 0.65 0.20 1"/></material>
  <material name="drum"><color rgba="0.30 0.30 0.30 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="-0.06 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.16 0.03 0.03"/></geometry>
      <material name="frame"/>
    </visual>
    <visual>
      <origin xyz="-0.12 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.015" length="0.03"/></geometry>
      <material name="drum"/>
    </visual>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="20" velocity="10"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.00375" iyz="0" izz="0.00375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.03" length="0.02"/></geometry>
      <material name="pulley"/>
    </visual>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.02 0.02"/></geometry>
      <material name="link"/>
    </visual>
    <visual>
      <origin xyz="0.08 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.015" length="0.03"/></geometry>
      <material name="drum"/>
    </visual>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="10"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.0015625" iyz="0" izz="0.0015625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.03" length="0.02"/></geometry>
      <material name="pulley"/>
    </visual>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.25 0.016 0.016"/></geometry>
      <material name="link"/>
    </visual>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tip"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
