# Held-out environment "vet_clinic": the waiting and exam area of a veterinary practice.
name: vet_clinic
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: rabbit, aliases: [bunny], position: [-3.5, -2.5], margin: 0.4}
  - {type: pet carrier, aliases: [carrier, crate], position: [-2.0, -4.0], margin: 0.5}
  - {type: veterinarian, aliases: [vet, Dr. Osei], position: [-1.0, -1.5], margin: 0.5}
  - {type: pet carrier, aliases: [carrier, crate], position: [-2.5, -0.5], margin: 0.5}
  - {type: exam table, aliases: [examination table], position: [0.5, -1.5], margin: 0.6}
