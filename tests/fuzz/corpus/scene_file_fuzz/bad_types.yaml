format: one
units: [mm]
robot: 3
parts: {}
