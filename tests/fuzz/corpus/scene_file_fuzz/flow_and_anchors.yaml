format: 1
units: in
robot: &r {name: r, mesh: box.obj, start: {}, goal: {position: [0, 0, 2]}}
parts:
  - {name: a, mesh: box.obj, play: 1e-3}
  - {name: b, mesh: box.obj, pose: {position: [0.5, -.5, 1e1], rotation: {quaternion: [0, 0, 0, 1]}}}
