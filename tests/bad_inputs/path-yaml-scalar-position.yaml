header:
  frame_id: map
poses:
  - pose:
      position: 3
