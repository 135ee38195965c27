# Held-out environment "courier_depot": the loading floor of a bicycle courier depot.
name: courier_depot
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: cargo bike, aliases: [cargo bicycle], position: [-3.5, -2.4], margin: 0.5}
  - {type: courier, aliases: [rider], position: [-2.1, -3.8], margin: 0.5}
  - {type: parcel stack, aliases: [parcels, packages], position: [-1.0, -1.6], margin: 0.5}
  - {type: e-scooter, aliases: [scooter], position: [-2.6, -0.5], margin: 0.4}
  - {type: cargo bike, aliases: [cargo bicycle], position: [0.3, -1.0], margin: 0.5}
