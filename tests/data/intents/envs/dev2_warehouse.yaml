# Dev2 environment: a warehouse with two pallets, a forklift and a shelving unit.
name: warehouse
start: [-6.0, 2.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: pallet, position: [-4.4, 1.2], margin: 0.5}
  - {type: forklift, position: [-3.2, 2.2], margin: 0.8}
  - {type: shelving unit, aliases: [racking, rack], position: [-2.4, 0.2], margin: 0.6}
  - {type: pallet, position: [-1.2, 1.0], margin: 0.4}
