header:
  frame_id: map
poses: []
