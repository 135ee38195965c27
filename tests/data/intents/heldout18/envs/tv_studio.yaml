# Held-out environment "tv_studio": the floor of a television studio during a news broadcast.
name: tv_studio
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: studio camera, aliases: [camera, pedestal camera], position: [-3.5, -2.5], margin: 0.5}
  - {type: presenter, aliases: [host, newsreader], position: [-2.0, -4.0], margin: 0.5}
  - {type: teleprompter, aliases: [prompter, autocue], position: [-1.0, -1.5], margin: 0.4}
  - {type: studio camera, aliases: [camera, pedestal camera], position: [0.5, -1.5], margin: 0.5}
  - {type: sandbag, aliases: [sand bag], position: [-1.5, 0.2], margin: 0.3}
