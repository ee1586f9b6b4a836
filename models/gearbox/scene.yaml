# Written by `nudge import gearbox.step`: one part per product instance of the
# assembly, each posed at its placement, its mesh the product in the STEP file.
# The file's length unit: millimetre; this scene's: mm.
# The goal: the robot out of the assembly's box through its nearest face.
#
# instance, product, size (mm, x y z of its box), triangles, colour (sRGB):
#   housing, housing, 100 x 100 x 80, 1572 triangles, colour 0.3 0.45 0.36
#   shaft, shaft, 15 x 15 x 40, 216 triangles, colour 0.78 0.79 0.82
#   bearing, bearing, 31 x 31 x 16, 476 triangles, colour 0.8 0.62 0.25
#   cover, cover, 60 x 60 x 20, 12 triangles, colour 0.76 0.77 0.79
#   screw-1, screw, 10 x 10 x 26, 436 triangles, colour 0.22 0.22 0.25
#   screw-2, screw, 10 x 10 x 26, 436 triangles, colour 0.22 0.22 0.25
#   screw-3, screw, 10 x 10 x 26, 436 triangles, colour 0.22 0.22 0.25
#   screw-4, screw, 10 x 10 x 26, 436 triangles, colour 0.22 0.22 0.25
#   screw-5, screw, 26 x 10 x 10, 436 triangles, colour 0.22 0.22 0.25
# assembly box: [-50, -50, 0] to [54, 50, 84]
format: 1
name: "gearbox"
units: mm
robot:
  name: "cover"
  mesh: {file: "gearbox.step", product: "cover"}
  start:
    position: [0, 0, 60]
  goal:
    remove: {direction: [0, 0, 1]}
parts:
  - name: "housing"
    mesh: {file: "gearbox.step", product: "housing"}
    pose:
      position: [0, 0, 0]
    color: [0.3, 0.45, 0.36]
  - name: "shaft"
    mesh: {file: "gearbox.step", product: "shaft"}
    pose:
      position: [0, 0, 0]
    play: 6
    color: [0.78, 0.79, 0.82]
  - name: "bearing"
    mesh: {file: "gearbox.step", product: "bearing"}
    pose:
      position: [0, 0, 0]
    play: 6
    color: [0.8, 0.62, 0.25]
  - name: "screw-1"
    mesh: {file: "gearbox.step", product: "screw"}
    pose:
      position: [-40.5, -40.5, 58]
    play: 6
    color: [0.22, 0.22, 0.25]
  - name: "screw-2"
    mesh: {file: "gearbox.step", product: "screw"}
    pose:
      position: [-40.5, 40.5, 58]
    play: 6
    color: [0.22, 0.22, 0.25]
  - name: "screw-3"
    mesh: {file: "gearbox.step", product: "screw"}
    pose:
      position: [40.5, -40.5, 58]
    play: 6
    color: [0.22, 0.22, 0.25]
  - name: "screw-4"
    mesh: {file: "gearbox.step", product: "screw"}
    pose:
      position: [40.5, 40.5, 58]
    play: 6
    color: [0.22, 0.22, 0.25]
  - name: "screw-5"
    mesh: {file: "gearbox.step", product: "screw"}
    pose:
      position: [28, 0, 75]
      rotation: {quaternion: [0.7071067811865476, 0, 0.7071067811865475, 0]}
    play: 6
    color: [0.22, 0.22, 0.25]
