# Held-out environment "tattoo_parlour": the front room and work stations of a tattoo studio.
name: tattoo_parlour
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: tattoo artist, aliases: [tattooist, artist], position: [-3.4, -2.4], margin: 0.5}
  - {type: ink bottle, aliases: [ink], position: [-2.2, -3.8], margin: 0.3}
  - {type: autoclave, aliases: [sterilizer], position: [-1.2, -1.0], margin: 0.5}
  - {type: ink bottle, aliases: [ink], position: [0.2, -0.6], margin: 0.3}
