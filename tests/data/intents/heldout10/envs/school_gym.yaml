# Held-out environment "school_gym": the gym hall of a primary school during a PE lesson.
name: school_gym
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pupil, aliases: [kid, child, schoolchild], position: [-3.6, -3.0], margin: 0.4}
  - {type: balance beam, aliases: [beam], position: [-2.0, -3.6], margin: 0.5}
  - {type: trampoline, position: [-1.2, -1.0], margin: 0.6}
  - {type: pupil, aliases: [kid, child, schoolchild], position: [0.2, -0.8], margin: 0.4}
  - {type: crash mat, aliases: [gym mat, mat], position: [-0.4, 0.6], margin: 0.5}
