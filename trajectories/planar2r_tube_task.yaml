# The pick-and-place task of trajectories/planar2r_cartesian.yaml with every waypoint a tool point
# (home too), at 200 samples/s: the task the design study data/planar2r_tube_design.yaml holds
# fixed while it changes the arm's lengths. x, y in m in the base frame (z = 0, the arm's plane),
# position only. `seed` starts the first waypoint's IK on the elbow-down branch (q2 < 0); every
# later one is seeded from the one before, and in a design study from its own solution for the
# design before.
joints: [shoulder, elbow]
rate: 200
profile: quintic
seed: [0.9958, -2.0341]
waypoints:
  - {t: 0.0, xyz: [0.95, 0.15, 0]}    # home
  - {t: 0.8, xyz: [1.2, -0.35, 0]}    # above pick
  - {t: 1.3, xyz: [1.2, -0.6, 0]}     # pick
  - {t: 1.6, xyz: [1.2, -0.6, 0]}     # pick, end of the dwell
  - {t: 2.1, xyz: [1.2, -0.35, 0]}    # above pick
  - {t: 3.0, xyz: [0.55, -0.95, 0]}   # above place
  - {t: 3.5, xyz: [0.55, -1.2, 0]}    # place
  - {t: 3.8, xyz: [0.55, -1.2, 0]}    # place, end of the dwell
  - {t: 5.0, xyz: [0.95, 0.15, 0]}    # home
