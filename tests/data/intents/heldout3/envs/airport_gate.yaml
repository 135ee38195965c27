# Held-out test environment test3: an airport departure gate with two passengers, two luggage carts and a vending machine.
name: airport gate
start: [-8.0, 0.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: passenger, aliases: [traveller, traveler], position: [-6.2, 1.0], margin: 0.5}
  - {type: luggage cart, aliases: [baggage trolley, baggage cart], position: [-4.8, -1.1], margin: 0.6}
  - {type: vending machine, position: [-3.4, 1.2], margin: 0.6}
  - {type: passenger, position: [-2.4, -0.9], margin: 0.5}
  - {type: luggage cart, position: [-1.2, 0.9], margin: 0.6}
