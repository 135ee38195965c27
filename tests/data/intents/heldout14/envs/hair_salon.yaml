# Held-out environment "hair_salon": the floor of a busy hair salon between the door and the till.
name: hair_salon
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: client, aliases: [customer], position: [-3.4, -2.9], margin: 0.5}
  - {type: poodle, position: [-2.6, -4.0], margin: 0.4}
  - {type: barber chair, aliases: [salon chair, styling chair], position: [-1.2, -1.7], margin: 0.5}
  - {type: barber chair, aliases: [salon chair, styling chair], position: [-0.4, 0.2], margin: 0.5}
