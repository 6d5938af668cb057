"""The vision model's output space, which the planner's cost maps read: 20 equal-width bins of μ on [0.25, 3.0]."""

import numpy as np

FRICTION_BIN_EDGES = np.linspace(0.25, 3.0, 21)
FRICTION_BIN_CENTERS = 0.5 * (FRICTION_BIN_EDGES[:-1] + FRICTION_BIN_EDGES[1:])
