"""Vision: per-pixel friction from camera images, learned from the robot's own traversals (paper Section 2.2)."""
