# Two rooms joined by a 1.2 m door; one person walks through it, one walks each room.
# Written by data/stress/make_scenes.py.
image: door_120.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
