# Held-out environment "natural_history_museum": the fossil hall of a natural history museum.
name: natural_history_museum
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: dinosaur skeleton, aliases: [dino, skeleton], position: [-3.5, -2.5], margin: 0.6}
  - {type: tour guide, aliases: [guide, docent], position: [-2.0, -4.0], margin: 0.5}
  - {type: meteorite, aliases: [space rock], position: [-1.0, -1.8], margin: 0.4}
  - {type: stuffed bear, aliases: [bear, taxidermy bear], position: [0.5, -1.2], margin: 0.5}
  - {type: tour guide, aliases: [guide, docent], position: [-0.2, 0.5], margin: 0.5}
