<?xml version="1.0"?>
<!-- tvplan test robot: every part of the URDF mapping (schemas/FORMAT.md, "Robots from URDF"). -->
<robot name="mapping">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://testpkg/meshes/tetra_m.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>
  <joint name="base_to_column" type="fixed">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
  </joint>
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/>
      <mass value="2"/>
      <inertia ixx="0.03" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.4" rpy="0.2 -0.1 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2" effort="80" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0.4 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0001" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="0" velocity="3"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.1 0.01 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <collision>
      <geometry><mesh filename="package://testpkg/meshes/tetra_mm.stl" scale="0.0001 0.0002 0.0001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2 0 0"/>
      <geometry><mesh filename="package://testpkg/meshes/tetra_mm.dae"/></geometry>
    </collision>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="forearm"/>
    <child link="carriage"/>
    <origin xyz="0.2 0 0" rpy="0.3 0 0"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="0" upper="0.1" effort="50" velocity="0.5"/>
  </joint>
  <link name="carriage">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="finger" type="prismatic">
    <parent link="carriage"/>
    <child link="finger_link"/>
    <origin xyz="0 0.03 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.05" upper="0.05" effort="20" velocity="0.2"/>
    <mimic joint="slide" multiplier="-0.5" offset="0.01"/>
  </joint>
  <link name="finger_link">
    <inertial>
      <origin xyz="0 0.01 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
    <collision><geometry><box size="0.01 0.02 0.04"/></geometry></collision>
  </link>
</robot>
