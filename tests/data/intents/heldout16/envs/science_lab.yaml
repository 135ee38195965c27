# Held-out environment "science_lab": a school science lab between two rows of benches.
name: science_lab
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: bunsen burner, aliases: [burner, gas burner], position: [-3.6, -2.7], margin: 0.4}
  - {type: lab assistant, aliases: [assistant, lab tech], position: [-2.4, -3.6], margin: 0.5}
  - {type: glassware cart, aliases: [glassware trolley, beaker cart], position: [-1.3, -0.4], margin: 0.5}
  - {type: skeleton model, aliases: [skeleton, anatomy skeleton], position: [0.3, -1.0], margin: 0.4}
  - {type: bunsen burner, aliases: [burner, gas burner], position: [-0.5, 0.8], margin: 0.4}
