# Held-out environment "tailor_workshop": the cutting and fitting floor of a tailor's workshop.
name: tailor_workshop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: mannequin, aliases: [dress form, dummy], position: [-3.4, -4.2], margin: 0.5}
  - {type: sewing machine, position: [-2.8, -2.2], margin: 0.5}
  - {type: mannequin, aliases: [dress form, dummy], position: [-1.2, -2.0], margin: 0.5}
  - {type: ironing board, aliases: [board], position: [-0.6, 0.0], margin: 0.6}
