# Held-out environment "chemistry_lab": a teaching laboratory of a university chemistry department.
name: chemistry_lab
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 250}
obstacles:
  - {type: fume hood, aliases: [hood, fume cupboard], position: [-3.7, -2.8], margin: 0.6}
  - {type: professor, aliases: [prof, lecturer], position: [-2.2, -3.5], margin: 0.5}
  - {type: distillation apparatus, aliases: [distillation setup], position: [-0.9, -0.1], margin: 0.5}
