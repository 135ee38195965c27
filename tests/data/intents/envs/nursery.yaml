# Dev-set environment: a toddler, a fish tank and two bookshelves.
name: nursery
start: [-4.0, 5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: toddler, aliases: [little one, kiddo], position: [-2.6, 3.0], margin: 0.6}
  - {type: bookshelf, position: [-1.5, 2.4], margin: 0.5}
  - {type: fish tank, position: [-1.2, 1.0], margin: 0.6}
  - {type: bookshelf, position: [-2.8, 1.8], margin: 0.5}
