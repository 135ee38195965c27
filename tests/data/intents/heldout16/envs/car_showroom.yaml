# Held-out environment "car_showroom": the sales floor of a car dealership.
name: car_showroom
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: convertible, aliases: [cabriolet, drop-top], position: [-3.5, -2.3], margin: 0.6}
  - {type: salesperson, aliases: [salesman, saleswoman, sales rep], position: [-2.3, -3.5], margin: 0.5}
  - {type: brochure stand, aliases: [brochure rack, leaflet stand], position: [-1.2, -0.3], margin: 0.4}
  - {type: charging station, aliases: [charger, ev charger], position: [0.2, -0.9], margin: 0.5}
