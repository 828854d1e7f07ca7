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
