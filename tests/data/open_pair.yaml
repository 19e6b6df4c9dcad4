# Two UR5-class mobile manipulators carrying a panel 3 m across an empty hall: the smallest
# problem every framework must solve (the baselines' tests, the tables' smoke cell).
name: open_pair
description: two robots, no obstacles, a 3 m carry
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [10, 10, 3]}
  obstacles: []
object:
  name: panel
  size: [2.0, 0.6, 0.08]
team:
  - name: r1
    robot: ../../configs/robots/ur5_omni.yaml
    grasp: {xyz: [-1.0, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.000000, 3.000000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]
  - name: r2
    robot: ../../configs/robots/ur5_omni.yaml
    grasp: {xyz: [1.0, 0, 0], rpy: [0, -1.5707963, 0]}
    start: [3.000000, 7.000000, -1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, -1.570796]
start: {xyz: [3.0, 5.0, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [6.0, 5.0, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 9.5]
  y: [0.5, 9.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
