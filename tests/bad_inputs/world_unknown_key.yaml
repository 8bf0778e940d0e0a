name: t
obstacles:
  - {type: circle, center: [0, 0], radus: 1}
