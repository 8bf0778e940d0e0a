name: t
obstacles:
  - {type: map_image, yaml: map_huge.yaml}
