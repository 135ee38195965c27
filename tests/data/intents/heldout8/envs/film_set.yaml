# Held-out environment "film_set": a sound stage during a break between takes.
name: film_set
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: actor, aliases: [actress, star], position: [-3.5, -2.7], margin: 0.5}
  - {type: camera dolly, aliases: [dolly], position: [-2.2, -3.9], margin: 0.5}
  - {type: light stand, aliases: [studio light], position: [-1.0, -1.6], margin: 0.4}
  - {type: fog machine, aliases: [smoke machine], position: [-1.6, 0.0], margin: 0.5}
