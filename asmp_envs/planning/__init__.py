"""Planning on physical-property maps (the paper's Sections 2.3 and 4).

``costs`` measures how fast an agent goes on each friction, per task (free walking, dragging a
payload); ``costmap`` turns an overhead image's per-pixel μ into seconds per metre on a ground
grid; ``astar`` finds the optimal path; ``follower`` walks it with the agent; ``experiment`` is
the paper's Figure 7 scene. Needs the ``planning`` extra (numba, scipy, OpenCV), not the zoo.
"""
