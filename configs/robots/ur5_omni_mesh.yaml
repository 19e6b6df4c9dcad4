# ur5_omni with mesh collision geometry, packaged as a ROS package would be: the URDF names its
# meshes package://ur5_omni_mesh/meshes/... (binary and ASCII STL, OBJ, COLLADA), checked as their
# convex hulls. Meshes and URDF are generated from ur5_omni.urdf by m3plan-make-mesh-robot; the
# SRDF by `m3plan check-robot --srdf-out` (adjacent and never-colliding pairs).
# Format: docs/robot-description.md
name: ur5_omni_mesh
urdf: ur5_omni_mesh/urdf/ur5_omni_mesh.urdf
packages: {ur5_omni_mesh: ur5_omni_mesh}
srdf: package://ur5_omni_mesh/config/ur5_omni_mesh.srdf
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
