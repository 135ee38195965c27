# Held-out environment "ferry_deck": the open passenger deck of a car ferry.
name: ferry_deck
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: greyhound, aliases: [hound], position: [-3.6, -3.0], margin: 0.4}
  - {type: deck chair, aliases: [deckchair, lounger], position: [-2.2, -3.4], margin: 0.5}
  - {type: anchor winch, aliases: [winch, windlass], position: [-1.5, -0.9], margin: 0.6}
  - {type: crew member, aliases: [crew, sailor], position: [0.0, -0.6], margin: 0.5}
  - {type: deck chair, aliases: [deckchair, lounger], position: [0.2, 0.7], margin: 0.5}
