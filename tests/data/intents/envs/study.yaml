# Test-set environment: a desk, two pillars, a china cabinet and a parrot.
name: study
start: [4.0, 5.0, 0.0, 0.0]
goal: [0.5, 0.0]
obstacles:
  - {type: desk, position: [3.2, 3.0], margin: 0.8}
  - {type: pillar, position: [2.0, 3.2], margin: 0.3}
  - {type: china cabinet, aliases: [display cabinet, vitrine], position: [1.6, 2.0], margin: 0.6}
  - {type: parrot, position: [2.8, 1.6], margin: 0.4}
  - {type: pillar, position: [0.9, 0.9], margin: 0.3}
