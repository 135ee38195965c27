# Held-out environment "garage": the workshop bay of a car repair garage.
name: garage
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: apprentice, aliases: [trainee], position: [-3.8, -3.0], margin: 0.5}
  - {type: engine hoist, aliases: [hoist, engine crane], position: [-2.6, -3.6], margin: 0.6}
  - {type: windshield, aliases: [windscreen], position: [-1.5, -0.7], margin: 0.4}
  - {type: welding cart, aliases: [welder, welding machine], position: [-0.4, -1.4], margin: 0.5}
  - {type: apprentice, aliases: [trainee], position: [0.2, 0.0], margin: 0.5}
