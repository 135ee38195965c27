# Held-out environment "bindery": the bench room of a bookbinding workshop.
name: bindery
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: book press, aliases: [nipping press, press], position: [-3.6, -2.7], margin: 0.6}
  - {type: bookbinder, aliases: [binder], position: [-2.3, -4.0], margin: 0.5}
  - {type: guillotine, aliases: [paper cutter], position: [-1.2, -1.2], margin: 0.5}
  - {type: glue pot, aliases: [glue], position: [0.3, -1.4], margin: 0.3}
