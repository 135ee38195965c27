# Held-out environment "yoga_studio": the practice room of a yoga studio between classes.
name: yoga_studio
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: instructor, aliases: [yogi, trainer], position: [-3.8, -2.6], margin: 0.5}
  - {type: singing bowl, aliases: [bowl], position: [-2.4, -3.6], margin: 0.4}
  - {type: exercise ball, aliases: [gym ball, swiss ball], position: [-1.2, -1.8], margin: 0.5}
  - {type: incense burner, aliases: [incense holder], position: [-0.1, -0.4], margin: 0.4}
