# Held-out environment "fire_station": the apparatus bay of a fire station.
name: fire_station
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: fire truck, aliases: [fire engine, engine], position: [-3.3, -2.0], margin: 0.7}
  - {type: dalmatian, position: [-2.0, -3.8], margin: 0.4}
  - {type: firefighter, aliases: [fireman, firefighters], position: [-0.6, -1.6], margin: 0.5}
  - {type: hose reel, aliases: [hose], position: [-1.6, 0.0], margin: 0.4}
