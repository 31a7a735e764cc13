# A U-shaped wall, open towards the robot, on the straight line from start to goal; two people cross behind it.
# Written by data/stress/make_scenes.py.
image: u_trap.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
