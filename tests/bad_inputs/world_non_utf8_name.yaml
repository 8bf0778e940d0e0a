name: café world
obstacles:
  - {type: circle, center: [2, 0], radius: 0.3}
