# Rooms off a 2.4 m hallway through 1.2 m doors; three people walk the hallway, one goes in and out of a room.
# Written by data/stress/make_scenes.py.
image: office.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
