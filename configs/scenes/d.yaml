# Scene (d) of the paper's Fig. 4: three robots in a denser hall. The first wall's opening is
# 3 m wide: too narrow for the team across it, so the panel must turn to pass (yaw), then turn back.
# Format: docs/problem-files.md
name: d
description: three robots, narrow opening that forces a turn, denser clutter
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [25, 15, 3]}
  obstacles:
    - box: {center: [8, 2.75], size: [1, 5.5], height: 2.5}
    - box: {center: [8, 12.25], size: [1, 5.5], height: 2.5}
    - cylinder: {center: [11, 3], radius: 0.6, height: 2}
    - cylinder: {center: [11, 12], radius: 0.6, height: 2}
    - box: {center: [12.5, 7.5], size: [1.2, 1.2], height: 0.5}
    - box: {center: [15.5, 4], size: [1, 8], height: 2.5}
    - box: {center: [15.5, 13.5], size: [1, 3], height: 2.5}
    - cylinder: {center: [18.5, 10.5], radius: 0.6, height: 2}
    - box: {center: [19, 3], size: [2, 1], height: 0.45}
    - box: {center: [21, 12.5], size: [1.5, 1.5], height: 2.0}
    - cylinder: {center: [20.5, 4.0], radius: 0.5, height: 2}
object:
  name: panel
  size: [2.4, 1.0, 0.08]
team:
  - name: r1
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [-1.2, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.500000, 5.300000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]
  - name: r2
    robot: ../robots/iiwa14_omni.yaml
    grasp: {xyz: [1.2, 0, 0], rpy: [0, -1.5707963, 0]}
    start: [3.500000, 9.900000, -1.570796, -0.661858, 1.391403, -1.940975, 1.475366, -0.127075, 0.802379, -1.082421]
  - name: r3
    robot: ../robots/ur5_omni.yaml
    grasp: {xyz: [0, 0.5, 0], rpy: [1.5707963, 0, 0]}
    # The arm from `m3plan solve-start --keep-bases` (until 2026-12-24 shoulder_lift started
    # 0.022 rad from its limit, which pinned the arm: docs/benchmarks.md, "Starts with room").
    start: [2.000000, 7.500000, -0.000000, -0.183647, -1.092649, 1.121065, 3.113176, 4.896036, -3.141593]
start: {xyz: [3.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [21.5, 7.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 24.5]
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
