# Held-out environment "art_gallery": an exhibition room of a small art gallery.
name: art_gallery
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: oil painting, aliases: [painting, canvas, easel], position: [-3.8, -2.6], margin: 0.5}
  - {type: marble statue, aliases: [statue], position: [-2.2, -3.2], margin: 0.5}
  - {type: visitor, aliases: [guest], position: [-1.6, -1.0], margin: 0.4}
  - {type: gallery bench, aliases: [bench, seat], position: [0.0, -1.2], margin: 0.5}
