# Held-out environment "camping_site": a grassy pitch on a campsite with a fire going.
name: camping_site
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: tent, position: [-3.8, -2.8], margin: 0.6}
  - {type: campfire, aliases: [fire pit, bonfire], position: [-2.0, -2.4], margin: 0.5}
  - {type: sheep, aliases: [lamb], position: [-1.8, -0.6], margin: 0.4}
  - {type: picnic table, aliases: [picnic bench], position: [0.0, -1.2], margin: 0.6}
  - {type: tent, position: [-0.6, 0.6], margin: 0.6}
