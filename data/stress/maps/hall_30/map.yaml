# An open 20 x 14 m hall; 30 people walk between random points by its walls.
# Written by data/stress/make_scenes.py.
image: hall_30.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
