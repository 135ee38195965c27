# Held-out environment "woodwork_classroom": a school woodwork room with its machines and timber.
name: woodwork_classroom
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: table saw, aliases: [saw], position: [-3.6, -2.3], margin: 0.6}
  - {type: sawhorse, aliases: [trestle], position: [-2.0, -4.0], margin: 0.4}
  - {type: carpentry tutor, aliases: [tutor], position: [-1.2, -1.8], margin: 0.5}
  - {type: sawhorse, aliases: [trestle], position: [-2.8, -0.4], margin: 0.4}
  - {type: lumber stack, aliases: [timber, planks], position: [0.3, -1.4], margin: 0.5}
