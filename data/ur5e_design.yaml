# Design study for data/ur5e.yaml on the Cartesian pick-and-place task
# trajectories/ur5e_cartesian.yaml (12 variables; the speed figure of the README):
#
#   torquesize optimize data/ur5e.yaml trajectories/ur5e_cartesian.yaml \
#     --design data/ur5e_design.yaml -o ur5e_optimised.yaml
#
# The six link segments and the masses of the five moving links and the payload's: the least
# utilised arm (every limit check tests, min_max_utilization) that still reaches every tool pose
# of the task, which is held (the joint trajectory is solved again by inverse kinematics for
# every design), with at most 20 kg of links and a payload of at least 3 kg. The links are given
# by mass, COM and inertia, so the scaling rules apply (README "Link geometry and stiffness"):
# a length stretches the COM and the inertia along the segment, a mass scales the inertia.
variables:
  - {path: shoulder_pan_joint.length,  min: 0.12,  max: 0.20}   # m (dh d)
  - {path: shoulder_lift_joint.length, min: 0.36,  max: 0.50}   # m (dh a)
  - {path: elbow_joint.length,         min: 0.33,  max: 0.46}   # m (dh a)
  - {path: wrist_1_joint.length,       min: 0.10,  max: 0.16}   # m (dh d)
  - {path: wrist_2_joint.length,       min: 0.08,  max: 0.12}   # m (dh d)
  - {path: wrist_3_joint.length,       min: 0.08,  max: 0.12}   # m (dh d)
  - {path: shoulder_lift_joint.mass,   min: 6.0,   max: 9.0}    # kg
  - {path: elbow_joint.mass,           min: 2.0,   max: 3.5}    # kg
  - {path: wrist_1_joint.mass,         min: 1.0,   max: 1.6}    # kg
  - {path: wrist_2_joint.mass,         min: 1.0,   max: 1.6}    # kg
  - {path: wrist_3_joint.mass,         min: 0.25,  max: 0.5}    # kg
  - {path: payload.mass,               min: 3.0,   max: 5.0}    # kg
objective: min_max_utilization
constraints:
  margin: 0.1
  mass_max: 20
algorithm: cobyla
starts: 2
max_evaluations: 2000
