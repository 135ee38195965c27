# Held-out environment "bowling_cafe": the café corner of a bowling alley, behind the lanes.
name: bowling_cafe
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: barista, position: [-3.5, -2.8], margin: 0.5}
  - {type: bar stool, aliases: [stool], position: [-2.3, -3.6], margin: 0.4}
  - {type: ball return, aliases: [ball machine], position: [-1.0, -1.6], margin: 0.6}
  - {type: trophy cabinet, aliases: [trophy case], position: [-0.2, 0.4], margin: 0.5}
