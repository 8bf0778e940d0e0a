name: t
obstacles:
  - {type: circle, center: [0, 0], radius: -0.3}
