name: t
obstacles:
  - {type: map_image, yaml: no_such_map.yaml}
