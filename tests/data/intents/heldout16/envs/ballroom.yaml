# Held-out environment "ballroom": the dance floor of a ballroom during a gala.
name: ballroom
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: dance couple, aliases: [couple, dancers], position: [-3.6, -2.6], margin: 0.6}
  - {type: ice sculpture, aliases: [ice swan], position: [-2.2, -3.5], margin: 0.5}
  - {type: candelabra, aliases: [candlestick stand, candle stand], position: [-1.0, -0.2], margin: 0.4}
  - {type: dance couple, aliases: [couple, dancers], position: [0.3, -1.0], margin: 0.6}
