# Scene (f) of the paper's Fig. 4: four robots. The middle wall's 5 m opening is too narrow for the
# team across it (turn) and has a beam from 1.35 m up (the panel's top must stay below it); behind
# it a 1.05 m block stands in the way (raise the panel over it while the bases go around): the
# panel must turn, rise and stay under the beam — six-dimensional motion.
# Format: docs/problem-files.md
name: f
description: four robots, a beam to pass under and a block to pass over
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [8, 3], size: [1, 6], height: 2.5}
    - box: {center: [8, 12.5], size: [1, 5], height: 2.5}
    - box: {center: [13, 2.5], size: [1, 5], height: 2.5}
    - box: {center: [13, 12.5], size: [1, 5], height: 2.5}
    - box: {center: [13, 7.5], size: [1, 5], height: 1.15, z_min: 1.35}
    - box: {center: [15.5, 7.5], size: [0.8, 1.0], height: 1.05}
    - cylinder: {center: [10.5, 11.5], radius: 0.5, height: 2}
    - cylinder: {center: [10.5, 3.5], radius: 0.5, height: 2}
    - box: {center: [19, 3.5], size: [1.5, 1.5], height: 2.0}
    - box: {center: [19.5, 11.5], size: [1.5, 1.5], height: 2.0}
    - box: {center: [21.5, 3.0], size: [1.0, 1.0], height: 0.45}
object:
  name: panel
  size: [2.4, 1.2, 0.08]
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
    grasp: {xyz: [0, 0.6, 0], rpy: [1.5707963, 0, 0]}
    start: [1.700000, 7.500000, -0.000000, 0.617046, 2.086629, 1.071090, 1.475366, 0.118054, 0.699664, 0.608142]
  - name: r4
    robot: ../robots/iiwa14_omni.yaml
    grasp: {xyz: [0, -0.6, 0], rpy: [-1.5707963, 0, 0]}
    start: [5.300000, 7.500000, 3.141593, -0.617046, 2.086629, -1.071090, 1.475366, -0.118054, 0.699664, -0.608142]
start: {xyz: [3.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [21.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 24.5]
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
