# Held-out environment "recycling_centre": the drop-off yard of a municipal recycling centre.
name: recycling_centre
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: skip, aliases: [dumpster], position: [-3.6, -2.4], margin: 0.6}
  - {type: baler, aliases: [baling press], position: [-2.2, -3.8], margin: 0.6}
  - {type: site worker, aliases: [worker, operative], position: [-1.4, -1.2], margin: 0.5}
  - {type: skip, aliases: [dumpster], position: [0.0, -1.8], margin: 0.6}
