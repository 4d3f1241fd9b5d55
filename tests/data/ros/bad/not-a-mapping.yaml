[image, resolution]
