# A 1.6 m corridor with a 1.2 m wide, 1.0 m deep niche 2.4 m ahead of the robot; two people come down it head-on, into the lobby behind.
# Written by data/stress/make_scenes.py.
image: niche_160.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
