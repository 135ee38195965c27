# Held-out environment "repair_garage": the workshop floor of a car repair garage.
name: repair_garage
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 250}
obstacles:
  - {type: oil drum, aliases: [oil barrel, drum, barrel], position: [-3.8, -2.9], margin: 0.5}
  - {type: tire stack, aliases: [tyre stack, tires, tyres, stack of tires], position: [-2.2, -3.4], margin: 0.5}
  - {type: sports car, aliases: [car], position: [-1.0, -0.2], margin: 0.7}
  - {type: oil drum, aliases: [oil barrel, drum, barrel], position: [0.2, -1.2], margin: 0.5}
