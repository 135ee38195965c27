# Held-out environment "pharmacy": the sales floor of a high-street pharmacy.
name: pharmacy
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pharmacist, aliases: [chemist], position: [-3.5, -2.5], margin: 0.5}
  - {type: perfume display, aliases: [perfume stand], position: [-2.0, -4.0], margin: 0.5}
  - {type: mobility scooter, aliases: [scooter], position: [-1.0, -1.5], margin: 0.6}
  - {type: blood pressure machine, aliases: [blood pressure kiosk, bp machine], position: [0.5, -1.5], margin: 0.5}
