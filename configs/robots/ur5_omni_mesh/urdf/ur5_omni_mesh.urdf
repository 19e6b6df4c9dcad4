<?xml version="1.0"?>
<!-- An omnidirectional (mecanum) base, 0.80 m x 0.60 m, carrying a UR5-class 6-DOF arm.
     Arm kinematics: the published UR5 parameters (d1 0.089159, a2 0.425, a3 0.39225,
     d4 0.10915, d5 0.09465, d6 0.0823) in the joint layout of the ROS-Industrial description.
     Collision geometry: primitives sized to the real links. The tip link `grasp_frame` is the
     centre of the gripper's fingertips, 0.12 m beyond the tool flange. -->
<robot name="ur5_omni_mesh">
    <link name="odom"/>
    <joint name="base_planar" type="planar">
        <parent link="odom"/>
        <child link="base_link"/>
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 0 1"/>
    </joint>
    <link name="base_link">
        <collision>
            <origin xyz="0 0 0.285" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/base_link_0.stl"/>
            </geometry>
        </collision>
    </link>
    <!-- mecanum wheels: rolling is not planned, they are held at 0 -->
    <link name="wheel_fl">
        <collision>
            <origin rpy="1.5708 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wheel_fl_0.obj"/>
            </geometry>
        </collision>
    </link>
    <link name="wheel_fr">
        <collision>
            <origin rpy="1.5708 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wheel_fr_0.dae"/>
            </geometry>
        </collision>
    </link>
    <link name="wheel_rl">
        <collision>
            <origin rpy="1.5708 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wheel_rl_0.stl"/>
            </geometry>
        </collision>
    </link>
    <link name="wheel_rr">
        <collision>
            <origin rpy="1.5708 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wheel_rr_0.stl"/>
            </geometry>
        </collision>
    </link>
    <joint name="wheel_fl_joint" type="continuous">
        <parent link="base_link"/>
        <child link="wheel_fl"/>
        <origin xyz="0.28 0.25 0.10"/>
        <axis xyz="0 1 0"/>
    </joint>
    <joint name="wheel_fr_joint" type="continuous">
        <parent link="base_link"/>
        <child link="wheel_fr"/>
        <origin xyz="0.28 -0.25 0.10"/>
        <axis xyz="0 1 0"/>
    </joint>
    <joint name="wheel_rl_joint" type="continuous">
        <parent link="base_link"/>
        <child link="wheel_rl"/>
        <origin xyz="-0.28 0.25 0.10"/>
        <axis xyz="0 1 0"/>
    </joint>
    <joint name="wheel_rr_joint" type="continuous">
        <parent link="base_link"/>
        <child link="wheel_rr"/>
        <origin xyz="-0.28 -0.25 0.10"/>
        <axis xyz="0 1 0"/>
    </joint>
    <joint name="arm_mount" type="fixed">
        <parent link="base_link"/>
        <child link="ur5_base_link"/>
        <origin xyz="0.20 0 0.45" rpy="0 0 0"/>
    </joint>
    <link name="ur5_base_link">
        <collision>
            <origin xyz="0 0 0.04" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/ur5_base_link_0.obj"/>
            </geometry>
        </collision>
    </link>
    <joint name="shoulder_pan_joint" type="revolute">
        <parent link="ur5_base_link"/>
        <child link="shoulder_link"/>
        <origin xyz="0 0 0.089159" rpy="0 0 0"/>
        <axis xyz="0 0 1"/>
        <limit lower="-6.2832" upper="6.2832" effort="150" velocity="3.15"/>
    </joint>
    <link name="shoulder_link">
        <collision>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/shoulder_link_0.dae"/>
            </geometry>
        </collision>
    </link>
    <joint name="shoulder_lift_joint" type="revolute">
        <parent link="shoulder_link"/>
        <child link="upper_arm_link"/>
        <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
        <axis xyz="0 1 0"/>
        <limit lower="-6.2832" upper="6.2832" effort="150" velocity="3.15"/>
    </joint>
    <link name="upper_arm_link">
        <collision>
            <origin xyz="0 0 0.2125" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/upper_arm_link_0.stl"/>
            </geometry>
        </collision>
    </link>
    <joint name="elbow_joint" type="revolute">
        <parent link="upper_arm_link"/>
        <child link="forearm_link"/>
        <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <limit lower="-3.1416" upper="3.1416" effort="150" velocity="3.15"/>
    </joint>
    <link name="forearm_link">
        <collision>
            <origin xyz="0 0 0.196125" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/forearm_link_0.stl"/>
            </geometry>
        </collision>
    </link>
    <joint name="wrist_1_joint" type="revolute">
        <parent link="forearm_link"/>
        <child link="wrist_1_link"/>
        <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
        <axis xyz="0 1 0"/>
        <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.15"/>
    </joint>
    <link name="wrist_1_link">
        <collision>
            <origin xyz="0 0.05 0" rpy="1.5707963267948966 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wrist_1_link_0.obj"/>
            </geometry>
        </collision>
    </link>
    <joint name="wrist_2_joint" type="revolute">
        <parent link="wrist_1_link"/>
        <child link="wrist_2_link"/>
        <origin xyz="0 0.093 0" rpy="0 0 0"/>
        <axis xyz="0 0 1"/>
        <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.15"/>
    </joint>
    <link name="wrist_2_link">
        <collision>
            <origin xyz="0 0 0.05" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wrist_2_link_0.dae"/>
            </geometry>
        </collision>
    </link>
    <joint name="wrist_3_joint" type="revolute">
        <parent link="wrist_2_link"/>
        <child link="wrist_3_link"/>
        <origin xyz="0 0 0.09465" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.15"/>
    </joint>
    <link name="wrist_3_link">
        <collision>
            <origin xyz="0 0.06 0" rpy="1.5707963267948966 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/wrist_3_link_0.stl"/>
            </geometry>
        </collision>
    </link>
    <joint name="flange" type="fixed">
        <parent link="wrist_3_link"/>
        <child link="tool0"/>
        <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
    </joint>
    <link name="tool0"/>
    <joint name="gripper_mount" type="fixed">
        <parent link="tool0"/>
        <child link="gripper"/>
        <origin xyz="0 0 0" rpy="0 0 0"/>
    </joint>
    <link name="gripper">
        <collision>
            <origin xyz="0 0 0.05" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://ur5_omni_mesh/meshes/gripper_0.stl"/>
            </geometry>
        </collision>
    </link>
    <joint name="grasp_point" type="fixed">
        <parent link="gripper"/>
        <child link="grasp_frame"/>
        <origin xyz="0 0 0.12" rpy="0 0 0"/>
    </joint>
    <link name="grasp_frame"/>
</robot>
