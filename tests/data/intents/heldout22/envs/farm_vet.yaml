# Held-out environment "farm_vet": the waiting room of a veterinary practice for farm animals.
name: farm_vet
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: donkey, aliases: [burro], position: [-3.5, -2.5], margin: 0.6}
  - {type: alpaca, position: [-2.0, -4.0], margin: 0.5}
  - {type: farmer, position: [-1.0, -1.5], margin: 0.4}
