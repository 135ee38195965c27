# Held-out environment "daycare_centre": the nap and play room of a nursery, with the class pet.
name: daycare_centre
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: crib, aliases: [cot], position: [-3.5, -2.5], margin: 0.5}
  - {type: guinea pig, aliases: [cavy], position: [-2.5, -4.0], margin: 0.3}
  - {type: teacher, aliases: [carer, nursery teacher], position: [-2.0, -1.5], margin: 0.5}
  - {type: play tent, aliases: [tent, teepee], position: [-0.5, -1.5], margin: 0.5}
  - {type: crib, aliases: [cot], position: [0.0, 0.5], margin: 0.5}
