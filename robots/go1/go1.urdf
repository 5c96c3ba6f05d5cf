<?xml version="1.0"?>
<!-- Unitree Go1, written for locobench from the numbers of Unitree's go1_description
     (unitreerobotics/unitree_ros robots/go1_description, as collected in the project's reference facts).
     Rotor masses (0.089 kg each) folded into their carrier links as point masses; primitive collisions only.
     See README.md next to this file. Frames: x forward, y left, z up; leg order FR, FL, RR, RL (Unitree). -->
<robot name="go1">
  <!-- trunk (floating base) with the four hip rotors folded in -->
  <link name="trunk">
    <inertial>
      <origin xyz="0.02087216 0.001871942 -0.0004679856" rpy="0 0 0"/>
      <mass value="5.56"/>
      <inertia ixx="0.01759238" ixy="-0.000244541" ixz="-0.0002908148" iyy="0.06765302" iyz="-4.153679e-05" izz="0.07707743"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3762 0.0935 0.114"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3762 0.0935 0.114"/>
      </geometry>
    </visual>
  </link>

  <!-- ===== FR leg ===== -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.1881 -0.04675 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.863" upper="0.863" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- hip with the thigh rotor folded in -->
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.004916599 0.00762615 -8.865e-05" rpy="0 0 0"/>
      <mass value="0.68"/>
      <inertia ixx="0.0003397324" ixy="1.459004e-05" ixz="1.246067e-06" iyy="0.0006215772" iyz="-1.575332e-06" izz="0.000408775"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </visual>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.686" upper="4.501" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- thigh with the calf rotor folded in -->
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.003047215 0.019315 -0.03050042" rpy="0 0 0"/>
      <mass value="1.009"/>
      <inertia ixx="0.004539149" ixy="-6.137711e-05" ixz="-0.000227532" iyy="0.00457738" iyz="-0.000610807" izz="0.0007578004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </visual>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.818" upper="-0.888" effort="35.55" velocity="20.06"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0 0 0"/>
      <mass value="0.135862"/>
      <inertia ixx="0.00108879" ixy="-2.6e-07" ixz="7.12e-06" iyy="0.00110043" iyz="2.08e-06" izz="2.4787e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </visual>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </visual>
  </link>

  <!-- ===== FL leg ===== -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.1881 0.04675 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.863" upper="0.863" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- hip with the thigh rotor folded in -->
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.004916599 -0.00762615 -8.865e-05" rpy="0 0 0"/>
      <mass value="0.68"/>
      <inertia ixx="0.0003397324" ixy="-1.459004e-05" ixz="1.246067e-06" iyy="0.0006215772" iyz="1.575332e-06" izz="0.000408775"/>
    </inertial>
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </visual>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.686" upper="4.501" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- thigh with the calf rotor folded in -->
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.003047215 -0.019315 -0.03050042" rpy="0 0 0"/>
      <mass value="1.009"/>
      <inertia ixx="0.004539149" ixy="6.137711e-05" ixz="-0.000227532" iyy="0.00457738" iyz="0.000610807" izz="0.0007578004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </visual>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.818" upper="-0.888" effort="35.55" velocity="20.06"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.006197 -0.001408 -0.116695" rpy="0 0 0"/>
      <mass value="0.135862"/>
      <inertia ixx="0.00108879" ixy="2.6e-07" ixz="7.12e-06" iyy="0.00110043" iyz="-2.08e-06" izz="2.4787e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </visual>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </visual>
  </link>

  <!-- ===== RR leg ===== -->
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.1881 -0.04675 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.863" upper="0.863" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- hip with the thigh rotor folded in -->
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.004916599 0.00762615 -8.865e-05" rpy="0 0 0"/>
      <mass value="0.68"/>
      <inertia ixx="0.0003397324" ixy="-1.459004e-05" ixz="-1.246067e-06" iyy="0.0006215772" iyz="-1.575332e-06" izz="0.000408775"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </visual>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.686" upper="4.501" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- thigh with the calf rotor folded in -->
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.003047215 0.019315 -0.03050042" rpy="0 0 0"/>
      <mass value="1.009"/>
      <inertia ixx="0.004539149" ixy="-6.137711e-05" ixz="-0.000227532" iyy="0.00457738" iyz="-0.000610807" izz="0.0007578004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </visual>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.818" upper="-0.888" effort="35.55" velocity="20.06"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.006197 0.001408 -0.116695" rpy="0 0 0"/>
      <mass value="0.135862"/>
      <inertia ixx="0.00108879" ixy="-2.6e-07" ixz="7.12e-06" iyy="0.00110043" iyz="2.08e-06" izz="2.4787e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </visual>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </visual>
  </link>

  <!-- ===== RL leg ===== -->
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.1881 0.04675 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.863" upper="0.863" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- hip with the thigh rotor folded in -->
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.004916599 -0.00762615 -8.865e-05" rpy="0 0 0"/>
      <mass value="0.68"/>
      <inertia ixx="0.0003397324" ixy="1.459004e-05" ixz="-1.246067e-06" iyy="0.0006215772" iyz="1.575332e-06" izz="0.000408775"/>
    </inertial>
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 0" rpy="1.5707963267949 0 0"/>
      <geometry>
        <cylinder radius="0.046" length="0.04"/>
      </geometry>
    </visual>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.686" upper="4.501" effort="23.7" velocity="30.1"/>
  </joint>
  <!-- thigh with the calf rotor folded in -->
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.003047215 -0.019315 -0.03050042" rpy="0 0 0"/>
      <mass value="1.009"/>
      <inertia ixx="0.004539149" ixy="6.137711e-05" ixz="-0.000227532" iyy="0.00457738" iyz="0.000610807" izz="0.0007578004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.0245 0.034"/>
      </geometry>
    </visual>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.818" upper="-0.888" effort="35.55" velocity="20.06"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.006197 -0.001408 -0.116695" rpy="0 0 0"/>
      <mass value="0.135862"/>
      <inertia ixx="0.00108879" ixy="2.6e-07" ixz="7.12e-06" iyy="0.00110043" iyz="-2.08e-06" izz="2.4787e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1065" rpy="0 1.5707963267949 0"/>
      <geometry>
        <box size="0.213 0.016 0.016"/>
      </geometry>
    </visual>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.213" rpy="0 0 0"/>
  </joint>
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
    </visual>
  </link>
</robot>
