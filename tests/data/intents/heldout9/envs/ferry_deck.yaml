# Held-out environment "ferry_deck": the open car deck of a passenger ferry.
name: ferry_deck
start: [0.0, -10.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
controller: {max_steps: 150}
obstacles:
  - {type: bollard, aliases: [mooring post], position: [-1.2, -7.5], margin: 0.4}
  - {type: seagull, aliases: [gull], position: [1.2, -6.0], margin: 0.4}
  - {type: deckhand, aliases: [sailor, crew member], position: [-1.0, -4.0], margin: 0.5}
  - {type: motorcycle, aliases: [motorbike, bike], position: [1.3, -2.5], margin: 0.6}
