# A scene built to defeat the fully decoupled framework (the paper's Fig. 3 / Fig. 6 situation):
# a 0.5 m wall runs across most of the hall. The panel can pass over it, so an object-only planner
# sends it straight across, but no base can cross the wall: only the 3.5 m gap at its end lets the
# team through, turned so that it fits. SCHF accepts only object poses the robots can hold and
# edges they can follow, so it finds the gap. Used by tests/unit/planning.
name: decoupled_trap
description: low wall the panel can cross but the bases cannot
environment:
  resolution: 0.05
  workspace: {min: [0, 0, 0], max: [16, 12, 3]}
  obstacles:
    - box: {center: [8.0, 4.25], size: [0.6, 8.5], height: 0.5}
object:
  name: panel
  size: [2.0, 0.6, 0.08]
team:
  - name: r1
    robot: ../../configs/robots/ur5_omni.yaml
    grasp: {xyz: [-1.0, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [3.000000, 2.500000, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]
  - name: r2
    robot: ../../configs/robots/ur5_omni.yaml
    grasp: {xyz: [1.0, 0, 0], rpy: [0, -1.5707963, 0]}
    start: [3.000000, 6.500000, -1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, -1.570796]
start: {xyz: [3.0, 4.5, 1.0], rpy: [0, 0, 1.5707963]}
goal: {xyz: [13.0, 4.5, 1.0], rpy: [0, 0, 1.5707963]}
bounds:
  x: [0.5, 15.5]
  y: [0.5, 11.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]
