# Omnidirectional base with a UR5-class arm. Format: docs/robot-description.md
name: ur5_omni
urdf: ur5_omni.urdf
base:
  planar_joint: base_planar
  footprint: {length: 0.80, width: 0.60}
  max_linear_velocity: 1.0     # m/s
  max_angular_velocity: 1.0    # rad/s
arm:
  root_link: ur5_base_link
  tip_link: grasp_frame
  nominal_reach: 0.85          # m, UR5 datasheet
  neutral: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
grasp_links: [gripper, grasp_frame, tool0, wrist_3_link]
allowed_collisions:
  - [base_link, ur5_base_link]
  - [ur5_base_link, shoulder_link]
  - [wrist_3_link, gripper]
