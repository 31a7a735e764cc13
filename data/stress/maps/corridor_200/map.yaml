# A 2.0 m corridor, 16 m long, with a 1.2 m wide, 1.0 m deep niche at its middle; two people walk it head-on.
# Written by data/stress/make_scenes.py.
image: corridor_200.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
