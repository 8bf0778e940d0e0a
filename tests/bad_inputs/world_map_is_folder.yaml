# A map_image whose yaml names a folder.
name: map_is_folder
obstacles:
  - type: map_image
    yaml: .
