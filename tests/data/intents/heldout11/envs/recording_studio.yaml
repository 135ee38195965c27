# Held-out environment "recording_studio": the live room of a recording studio, from the door to the control-room window.
name: recording_studio
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: microphone stand, aliases: [mic stand], position: [-3.4, -4.0], margin: 0.4}
  - {type: guitarist, aliases: [guitar player], position: [-3.6, -2.2], margin: 0.5}
  - {type: harp, position: [-1.4, -2.6], margin: 0.5}
  - {type: microphone stand, aliases: [mic stand], position: [-1.8, -0.8], margin: 0.4}
  - {type: mixing console, aliases: [mixing desk, console, mixer], position: [0.2, -0.8], margin: 0.6}
