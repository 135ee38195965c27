# Held-out environment "departure_gate": the seating and boarding area at an airport departure gate.
name: departure_gate
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pilot, aliases: [captain], position: [-3.6, -2.8], margin: 0.5}
  - {type: beagle, aliases: [sniffer dog], position: [-2.6, -4.0], margin: 0.4}
  - {type: charging station, aliases: [charging point, phone charger], position: [-1.5, -1.2], margin: 0.5}
  - {type: glass partition, aliases: [glass wall, partition], position: [0.2, -1.4], margin: 0.6}
  - {type: pilot, aliases: [captain], position: [-0.6, 0.2], margin: 0.5}
