joints: [shoulder, elbow]
rate: 50
profile: spline
seed: [0.5, -1]
waypoints:
  - {t: 0, xyz: [1.0, 0.5, 0]}
  - {t: 1, xyz: [2.0, 1.5, 0]}
  - {t: 2, xyz: [0.5, 0.5, 0], rpy: [0, 0, "30 deg"]}
