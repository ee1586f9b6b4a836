format: 1
name: fuzz
units: mm
robot:
  name: peg
  mesh: box.obj
  start:
    position: [0, 0, -5]
    rotation: {rpy_deg: [1e6, -1e-310, 0]}
  goal:
    position: [0, 0, 5]
parts:
  - name: frame
    mesh: box.stl
    pose: {position: [3, 0, 0]}
  - name: tab
    mesh: [box.obj, box.stl]
    play: 0.5
    scale: [1e-6, -1e6, 25.4]
bounds:
  min: [-10, -10, -10]
  max: [10, 10, 10]
planner:
  time_limit_s: 1
  seed: 1
