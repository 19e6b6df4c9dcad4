name: small-room
description: scene (a)'s team in an 8 m x 15 m room
environment:
  workspace:
    min:
      - 0
      - 0
      - 0
    max:
      - 8
      - 15
      - 3
  file: room.bt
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
goal: {xyz: [6.7999999999999998, 7.5, 1], rpy: [0, 0, 1.5707963]}
bounds:
  x:
    - 0.5
    - 7.5
  y: [0.5, 14.5]
  z: [0.7, 1.4]
  roll: [-0.25, 0.25]
  pitch: [-0.25, 0.25]
  yaw: [-3.1416, 3.1416]