name: t
obstacles: [
  - {type: box
