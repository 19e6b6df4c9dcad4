# Scene (b) of the paper's Fig. 4: two identical UR5-class mobile manipulators. A wall with a
# 6 m gap whose middle is blocked by a low bench (cross it: panel over the bench, bases through
# the side channels), a second offset wall, pillars and low benches.
# Format: docs/problem-files.md
name: b
description: identical team of two, two walls, crossing a low bench
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [8, 2.25], size: [1, 4.5], height: 2.5}
    - box: {center: [8, 12.75], size: [1, 4.5], height: 2.5}
    - box: {center: [8, 7.5], size: [1, 2], height: 0.5}
    - box: {center: [14.5, 3.5], size: [1, 7], height: 2.5}
    - box: {center: [14.5, 14], size: [1, 2], height: 2.5}
    - cylinder: {center: [11, 3], radius: 0.5, height: 2.0}
    - cylinder: {center: [11, 12], radius: 0.5, height: 2.0}
    - cylinder: {center: [19, 7.5], radius: 0.6, height: 2.0}
    - cylinder: {center: [20, 12], radius: 0.5, height: 2.0}
    - box: {center: [18, 3], size: [2, 1], height: 0.4}
    - box: {center: [20.5, 5], size: [1, 2], height: 0.45}
object:
  name: panel
  size: [2.0, 0.6, 0.08]
team:
  - name: r1
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [-1, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.000000, 5.500000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]
  - name: r2
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [1, 0, 0], rpy: [0, -1.5707963, 0]}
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
