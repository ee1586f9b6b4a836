format: 1
units: m
robot: {name: r, mesh: box.obj, start: {position: [0, 0, 0]}, goal: {position: [1, 1, 1]}}
parts: [{name: p, mesh: box.stl, pose: {position: [5, 5, 5]}}]
