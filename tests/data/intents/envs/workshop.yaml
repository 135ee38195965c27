# Dev-set environment: a workshop with a workbench, two bicycles, a lawn mower and a filing cabinet.
name: workshop
start: [6.0, -4.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: workbench, aliases: [bench, work table], position: [4.2, -2.2], margin: 0.7}
  - {type: bicycle, position: [3.0, -2.6], margin: 0.5}
  - {type: lawn mower, position: [2.4, -1.2], margin: 0.6}
  - {type: bicycle, position: [1.6, -0.6], margin: 0.4}
  - {type: filing cabinet, position: [0.9, -1.8], margin: 0.5}
