# Held-out environment "theatre_backstage": the wings and corridor behind a theatre stage.
name: theatre_backstage
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: stagehand, aliases: [crew member], position: [-4.0, -2.8], margin: 0.5}
  - {type: costume rack, aliases: [clothes rail, wardrobe rail], position: [-2.3, -3.8], margin: 0.5}
  - {type: spotlight, aliases: [follow spot], position: [-1.8, -1.0], margin: 0.4}
  - {type: ballerina, aliases: [dancer], position: [-0.3, -2.0], margin: 0.5}
  - {type: stagehand, aliases: [crew member], position: [0.8, -0.6], margin: 0.5}
