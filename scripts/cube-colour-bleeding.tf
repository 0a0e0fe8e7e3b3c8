obscurance-transfer-function 1
# The cube phantom (labels: 1 left wall, 2 right wall, 3 floor) set up for colour bleeding
# (the paper's Fig. 4), used with --density opacity --spectral.  The walls are denser
# (opacity 1) than the floor (0.5): they occlude the floor, so its spectral obscurance takes
# their colours near them.  With the phantom's own look the floor is the densest label, is
# never occluded by the walls and shows no tint.  The floor stays opaque (it is 8 voxels
# thick at 128^3).
opacity 0 0
opacity 1 1
opacity 2 1
opacity 3 0.5
color 1 0.1 0.9 0.1
color 2 0.05 0.15 1
color 3 1 1 1
