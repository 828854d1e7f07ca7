joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
rate: 500
profile: quintic
waypoints:
  - {t: 0.0, q: [0.3464, -1.853, 2.0353, -1.7531, -1.5708, -0.0837]}       # home
  - {t: 0.8, xyz: [-0.55, -0.25, 0.20], rpy: ["180 deg", 0, "99.28 deg"]}  # above pick
  - {t: 1.2, xyz: [-0.55, -0.25, 0.10], rpy: ["180 deg", 0, "99.28 deg"]}  # pick
  - {t: 1.5, xyz: [-0.55, -0.25, 0.10], rpy: ["180 deg", 0, "99.28 deg"]}  # pick, end of the dwell
  - {t: 1.9, xyz: [-0.55, -0.25, 0.20], rpy: ["180 deg", 0, "99.28 deg"]}  # above pick
  - {t: 3.3, xyz: [-0.20, 0.55, 0.20], rpy: ["180 deg", 0, "4.82 deg"]}    # above place
  - {t: 3.7, xyz: [-0.20, 0.55, 0.10], rpy: ["180 deg", 0, "4.82 deg"]}    # place
  - {t: 4.0, xyz: [-0.20, 0.55, 0.10], rpy: ["180 deg", 0, "4.82 deg"]}    # place, end of the dwell
  - {t: 5.4, q: [0.3464, -1.853, 2.0353, -1.7531, -1.5708, -0.0837]}       # home
