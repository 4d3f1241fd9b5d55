# A 20 m x 14 m office floor in ROS map_server format (drawn in map_saver's conventions:
# black walls, white free space, grey 205 unknown: with free_thresh 0.196, as in the ROS wiki,
# 205 reads as unknown, which slimepath treats as occupied by default). Import with
#   slimepath import-ros --yaml maps/ros/office.yaml --start 1.5,4.5 --goal 16.5,12.5 --out office.ron
image: office.pgm
mode: trinary
resolution: 0.1
origin: [-0.5, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
