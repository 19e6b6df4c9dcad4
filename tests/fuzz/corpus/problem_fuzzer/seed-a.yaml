# Scene (a) of the paper's Fig. 4: a heterogeneous team (iiwa-14-class and UR5-class mobile
# manipulators) carries a 2 m panel from the left to the right of a 25 m x 15 m hall with a few
# tall obstacles and one low one the panel can pass over. Format: docs/problem-files.md
name: a
description: heterogeneous team of two, sparse obstacles, one crossable
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [8.0, 3.5], size: [1.5, 3.0], height: 2.0}
    - box: {center: [8.0, 11.5], size: [1.5, 3.0], height: 2.0}
    - cylinder: {center: [13.0, 7.5], radius: 0.8, height: 2.0}
    - box: {center: [17.5, 7.5], size: [1.0, 1.2], height: 0.45}
    - box: {center: [17.0, 2.0], size: [2.0, 2.0], height: 1.5}
    - box: {center: [18.0, 13.0], size: [2.0, 2.0], height: 1.5, yaw: 0.5}
object:
  name: panel
  size: [2.0, 0.6, 0.08]
team:
  - name: r1
    robot: ../robots/iiwa14_omni.yaml
    grasp: {xyz: [-1.0, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.000000, 5.300000, 1.570796, 0.639161, 1.339558, -1.131065, -1.475366, 0.121130, -0.809716, 1.000961]
  - name: r2
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [1.0, 0, 0], rpy: [0, -1.5707963, 0]}
    start: [3.000000, 9.500000, -1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, -1.570796]
start: {xyz: [3.0, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [22.0, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 24.5]
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
