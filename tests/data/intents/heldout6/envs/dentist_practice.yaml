# Held-out environment "dentist_practice": the treatment room of a dentist's practice.
name: dentist_practice
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: dental chair, aliases: [dentist's chair], position: [-3.0, -3.8], margin: 0.6}
  - {type: instrument tray, aliases: [tray], position: [-2.6, -2.0], margin: 0.3}
  - {type: dentist, aliases: [doctor], position: [-1.0, -1.6], margin: 0.5}
  - {type: x-ray machine, aliases: [x-ray, xray], position: [-0.2, 0.0], margin: 0.5}
