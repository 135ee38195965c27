# Held-out environment "nursery": the playroom of a children's nursery.
name: nursery
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: child, aliases: [kid, little one], position: [-3.6, -4.4], margin: 0.4}
  - {type: rocking horse, position: [-3.0, -2.3], margin: 0.5}
  - {type: playpen, aliases: [play pen, play yard], position: [-1.4, -2.6], margin: 0.6}
  - {type: child, aliases: [kid, little one], position: [-1.0, -0.3], margin: 0.4}
  - {type: nanny, aliases: [caregiver, carer], position: [0.2, -0.8], margin: 0.5}
