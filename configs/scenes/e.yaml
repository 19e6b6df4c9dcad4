# Scene (e) of the paper's Fig. 4: four robots (two UR5-class at the ends, two iiwa-14-class at
# the sides) carry a 2.4 m x 1.2 m panel through three staggered walls, pillars and low obstacles.
# Format: docs/problem-files.md
name: e
description: four robots, three staggered walls, heavy clutter
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [6.5, 3.5], size: [1, 7], height: 2.5}
    - box: {center: [6.5, 14], size: [1, 2], height: 2.5}
    - box: {center: [12.5, 0.5], size: [1, 1], height: 2.5}
    - box: {center: [12.5, 11.25], size: [1, 7.5], height: 2.5}
    - box: {center: [17.5, 4], size: [1, 8], height: 2.5}
    - box: {center: [17.5, 14.25], size: [1, 1.5], height: 2.5}
    - cylinder: {center: [4.5, 12.0], radius: 0.6, height: 2}
    - cylinder: {center: [21.5, 11.5], radius: 0.5, height: 2}
    - box: {center: [9.5, 2.0], size: [1.5, 1.5], height: 0.45}
    - box: {center: [20.5, 2.5], size: [1.5, 1.5], height: 0.45}
    - box: {center: [22.5, 13.0], size: [1.5, 1.5], height: 2.0}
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
    # Where `m3plan solve-start` places it (until 2026-12-24 at (5.3, 7.5), 0.25 m from the first
    # wall: f_RC 0.284 at the start, below the threshold; docs/benchmarks.md, "Starts with room").
    start: [5.159220, 7.947831, 3.141593, 0.127401, 1.770489, -1.458071, 1.323259, -0.213425, 1.433104, -0.058878]
start: {xyz: [3.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [21.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 24.5]
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
