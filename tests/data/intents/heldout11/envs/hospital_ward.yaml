# Held-out environment "hospital_ward": the corridor of a hospital ward between the nurses' station and the lifts.
name: hospital_ward
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: doctor, aliases: [physician], position: [-3.6, -2.8], margin: 0.5}
  - {type: crash cart, aliases: [crash trolley, resus trolley], position: [-2.2, -3.8], margin: 0.5}
  - {type: laundry hamper, aliases: [hamper, linen basket], position: [-1.2, -0.6], margin: 0.4}
  - {type: ultrasound machine, aliases: [ultrasound, scanner], position: [0.2, -1.4], margin: 0.5}
  - {type: doctor, aliases: [physician], position: [-0.8, 0.6], margin: 0.5}
