# The pick-and-place cycle of trajectories/planar2r_pick_place.yaml written as tool points instead
# of joint angles: `torquesize traj trajectories/planar2r_cartesian.yaml --model data/planar2r_point.yaml`
# (any planar 2R model whose joints are shoulder and elbow: the IK is solved for its lengths).
# x, y in m in the base frame, z = 0 (the arm's plane); no rpy: position only (a 2R arm cannot also
# choose its tool's angle). Home is given as joint angles (elbow down, q2 < 0); every tool point is
# solved seeded from the waypoint before it, so the whole cycle stays on that elbow branch.
joints: [shoulder, elbow]
rate: 1000
profile: quintic
waypoints:
  - {t: 0.0, q: [0.9958, -2.0341]}    # home, x,y = (0.95, 0.15) m
  - {t: 0.8, xyz: [1.2, -0.35, 0]}    # above pick
  - {t: 1.3, xyz: [1.2, -0.6, 0]}     # pick
  - {t: 1.6, xyz: [1.2, -0.6, 0]}     # pick, end of the dwell
  - {t: 2.1, xyz: [1.2, -0.35, 0]}    # above pick
  - {t: 3.0, xyz: [0.55, -0.95, 0]}   # above place
  - {t: 3.5, xyz: [0.55, -1.2, 0]}    # place
  - {t: 3.8, xyz: [0.55, -1.2, 0]}    # place, end of the dwell
  - {t: 5.0, q: [0.9958, -2.0341]}    # home
