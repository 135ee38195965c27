# Held-out environment "boarding_kennel": the run and grooming corner of a dog boarding kennel.
name: boarding_kennel
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: husky, aliases: [huskies], position: [-3.5, -2.5], margin: 0.4}
  - {type: dog walker, aliases: [walker], position: [-2.2, -4.0], margin: 0.5}
  - {type: husky, aliases: [huskies], position: [-1.0, -2.6], margin: 0.4}
  - {type: grooming table, position: [-2.6, -0.8], margin: 0.6}
  - {type: water bowl, aliases: [bowl], position: [0.2, -1.2], margin: 0.3}
