# Held-out environment "server_room": aisles of racks in a data centre.
name: server_room
start: [0.0, -8.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
controller: {max_steps: 150}
obstacles:
  - {type: server rack, aliases: [rack, servers], position: [-1.2, -6.0], margin: 0.6}
  - {type: technician, aliases: [tech], position: [1.2, -4.5], margin: 0.5}
  - {type: server rack, aliases: [rack, servers], position: [-1.0, -3.0], margin: 0.6}
  - {type: fire extinguisher, aliases: [extinguisher], position: [1.0, -2.0], margin: 0.3}
  - {type: cooling unit, aliases: [air conditioner, AC unit], position: [-1.3, -1.0], margin: 0.5}
