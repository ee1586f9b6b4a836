format: 1
name: fuzz
units: mm
robot:
  name: peg
  mesh: box.obj
  start:
    position: [0, 0, -5]
    rotation: {rpy_deg: [0, 0, 0]}
  goal:
    position: [0, 1.7e9, 1e200]
parts:
  - name: frame
    mesh: box.stl
    pose: {position: [3, 0, 0]}
  - name: tab
    mesh: [box.obj, box.stl]
    play: 1e-400
bounds:
  min: [-10, -10, -10]
  max: [10, 10, 10]
planner:
  time_limit_s: 1
  seed: 18446744073709551615
  threads: 256
  obstacle_weight: 1e9
  resolution: 1e30
  max_nodes: 18446744073709551616
