# KMR-class omnidirectional base with an iiwa-14-class 7-DOF arm. Format: docs/robot-description.md
name: iiwa14_omni
urdf: iiwa14_omni.urdf
base:
  joints: {x: base_x, y: base_y, yaw: base_yaw}
  footprint: {length: 1.10, width: 0.63}
  max_linear_velocity: 1.0     # m/s
  max_angular_velocity: 0.8    # rad/s
arm:
  root_link: iiwa_link_0
  tip_link: grasp_frame
  nominal_reach: 0.82          # m, LBR iiwa 14 R820 datasheet
  neutral: [0.0, 0.6, 0.0, 1.4, 0.0, 0.9, 0.0]
grasp_links: [gripper, grasp_frame, iiwa_link_ee, iiwa_link_7]
allowed_collisions:
  - [base_link, iiwa_link_0]
  - [iiwa_link_7, gripper]
