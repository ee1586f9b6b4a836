# The scene format's example (SCENE-FORMAT.md) with meshes: a 10 x 10 x 20 mm peg
# passes down through a 12 x 12 mm slot in a 4 mm plate. The tab reaches 2.5 mm into the
# slot, so the peg cannot pass unless the tab gives way by at least 0.5 mm; its play of
# 1.5 mm allows that.
format: 1
name: slot-tab
units: mm
robot:
  name: peg
  mesh: meshes/peg.stl
  start:
    position: [0, 0, -40]
    rotation: {rpy_deg: [0, 0, 0]}
  goal:
    position: [0, 0, 60]
parts:
  - name: frame
    mesh: meshes/frame.stl
    pose: {position: [0, 0, 0]}
  - name: tab
    mesh: meshes/tab.stl
    play: 1.5
bounds:
  min: [-30, -30, -60]
  max: [30, 30, 80]
planner:
  time_limit_s: 30
  seed: 1
