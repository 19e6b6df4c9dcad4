# Scene (c) of the paper's Fig. 4: three robots (two UR5-class, one iiwa-14-class) carry a
# 2.4 m x 1.0 m panel through two walls with gaps, pillars and low obstacles to cross.
# Format: docs/problem-files.md
name: c
description: three robots, two walls, pillars, low obstacles
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [7, 2.75], size: [1, 5.5], height: 2.5}
    - box: {center: [7, 13], size: [1, 4], height: 2.5}
    - box: {center: [13, 2], size: [1, 4], height: 2.5}
    - box: {center: [13, 11], size: [1, 8], height: 2.5}
    - box: {center: [10, 7.5], size: [1.0, 1.0], height: 0.5}
    - cylinder: {center: [10, 11], radius: 0.6, height: 2}
    - cylinder: {center: [10, 4], radius: 0.6, height: 2}
    - cylinder: {center: [16.5, 7], radius: 0.7, height: 2}
    - box: {center: [17, 12], size: [2, 1.2], height: 0.45}
    - box: {center: [19.5, 4], size: [1.5, 1.5], height: 2.0}
    - box: {center: [20, 9.5], size: [1.0, 1.0], height: 0.5}
object:
  name: panel
  size: [2.4, 1.0, 0.08]
team:
  - name: r1
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [-1.2, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.500000, 5.300000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]
  - name: r2
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [1.2, 0, 0], rpy: [0, -1.5707963, 0]}
    start: [3.500000, 9.700000, -1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, -1.570796]
  - name: r3
    robot: ../robots/iiwa14_omni.yaml
    grasp: {xyz: [0, 0.5, 0], rpy: [1.5707963, 0, 0]}
    start: [1.800000, 7.500000, -0.000000, 0.617046, 2.086629, 1.071090, 1.475366, 0.118054, 0.699664, 0.608142]
start: {xyz: [3.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [21.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 24.5]
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
