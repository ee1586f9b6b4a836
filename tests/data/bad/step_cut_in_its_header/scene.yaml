format: 1
name: bad-input-base
units: mm
robot:
  name: peg
  mesh: ../_meshes/box.obj
  start:
    position: [0, 0, -5]
    rotation: {rpy_deg: [0, 0, 0]}
  goal:
    position: [0, 0, 5]
parts:
  - name: frame
    mesh: cut.stp
    pose: {position: [3, 0, 0]}
  - name: tab
    mesh: ../_meshes/box.obj
    pose: {position: [-3, 0, 0]}
    play: 0.5
bounds:
  min: [-10, -10, -10]
  max: [10, 10, 10]
planner:
  time_limit_s: 1
  seed: 1
