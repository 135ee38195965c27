# Held-out environment "wine_cellar": the vaulted ageing cellar of a wine estate.
name: wine_cellar
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: wine barrel, aliases: [barrel, cask], position: [-4.0, -2.9], margin: 0.6}
  - {type: sommelier, aliases: [somm, wine steward], position: [-2.4, -3.2], margin: 0.5}
  - {type: decanter, aliases: [carafe], position: [-1.8, -1.0], margin: 0.4}
  - {type: wine barrel, aliases: [barrel, cask], position: [-0.3, -1.6], margin: 0.6}
  - {type: decanter, aliases: [carafe], position: [0.0, 0.4], margin: 0.4}
