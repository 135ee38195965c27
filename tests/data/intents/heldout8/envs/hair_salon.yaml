# Held-out environment "hair_salon": the cutting floor of a hair salon, between the wash basins and the chairs.
name: hair_salon
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: stylist, aliases: [hairdresser, barber], position: [-3.6, -2.8], margin: 0.5}
  - {type: hood dryer, aliases: [dryer, hair dryer], position: [-2.4, -4.0], margin: 0.5}
  - {type: wash basin, aliases: [sink, shampoo bowl], position: [-1.5, -1.2], margin: 0.5}
  - {type: styling trolley, aliases: [trolley, cart], position: [0.2, -1.4], margin: 0.4}
  - {type: stylist, aliases: [hairdresser, barber], position: [-0.8, 0.4], margin: 0.5}
