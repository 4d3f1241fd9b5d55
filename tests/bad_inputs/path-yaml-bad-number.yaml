header:
  frame_id: map
poses:
  - pose:
      position: {x: -8.0, y: 0.0, z: 0.0}
  - pose:
      position: {x: one, y: 0.0, z: 0.0}
