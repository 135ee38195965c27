# Held-out environment "fire_station": the engine bay of a fire station with the trucks out.
name: fire_station
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: fire chief, aliases: [chief, captain], position: [-3.2, -3.8], margin: 0.5}
  - {type: ladder, aliases: [extension ladder], position: [-2.8, -1.9], margin: 0.5}
  - {type: generator, aliases: [backup generator], position: [-1.0, -1.5], margin: 0.6}
  - {type: ladder, aliases: [extension ladder], position: [0.2, -0.3], margin: 0.5}
