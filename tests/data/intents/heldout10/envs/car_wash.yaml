# Held-out environment "car_wash": the bay of a hand car wash.
name: car_wash
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: parked car, aliases: [car, vehicle], position: [-3.2, -3.8], margin: 0.6}
  - {type: pressure washer, aliases: [jet washer, power washer], position: [-2.6, -1.8], margin: 0.4}
  - {type: attendant, aliases: [worker, car wash attendant], position: [-0.8, -1.6], margin: 0.4}
  - {type: parked car, aliases: [car, vehicle], position: [-0.4, 0.4], margin: 0.6}
