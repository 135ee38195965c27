# Held-out environment "hospital_playroom": the playroom on a children's hospital ward.
name: hospital_playroom
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 250}
obstacles:
  - {type: dollhouse, aliases: [doll house, doll's house], position: [-3.6, -2.8], margin: 0.5}
  - {type: nurse, position: [-2.4, -3.6], margin: 0.5}
  - {type: wheelchair, position: [-1.2, -0.4], margin: 0.5}
  - {type: ball pit, aliases: [ball pool], position: [0.2, -1.0], margin: 0.6}
  - {type: nurse, position: [-0.6, 0.6], margin: 0.5}
