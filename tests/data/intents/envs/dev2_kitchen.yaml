# Dev2 environment: a kitchen with a stove, a knife block, two trash bins and a high chair.
name: kitchen
start: [-5.0, -4.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: stove, aliases: [cooker, hob], position: [-3.8, -2.6], margin: 0.6}
  - {type: knife block, position: [-2.6, -2.4], margin: 0.3}
  - {type: trash bin, aliases: [garbage can, bin], position: [-3.0, -3.6], margin: 0.5}
  - {type: high chair, position: [-1.6, -1.0], margin: 0.5}
  - {type: trash bin, position: [-0.8, -1.6], margin: 0.4}
