name: t
obstacles:
  - {type: circle, center: [1e7, 0], radius: 1}
