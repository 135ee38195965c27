# A test environment with other obstacle types than the paper's: a cat and a glass table.
name: kitchen
start: [-5.0, -5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: cat, position: [-1.0, -3.0], margin: 0.5}
  - {type: glass table, position: [-3.0, -1.0], margin: 0.6}
personalization:
  gamma0: 0.4
  update_constant: {cat: 2.0, glass table: 1.5}
