# The short way is a 1.6 m corridor a person stands in; the long way round is free.
# Written by data/stress/make_scenes.py.
image: dead_end.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
