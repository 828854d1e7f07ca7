# Design study for data/planar2r_tube.yaml with the task trajectories/planar2r_tube_task.yaml:
#
#   torquesize optimize data/planar2r_tube.yaml trajectories/planar2r_tube_task.yaml \
#     --design data/planar2r_tube_design.yaml -o planar2r_tube_light.yaml
#
# The lightest arm of two aluminium tubes that still carries the 2 kg payload between the task's
# Cartesian points within 90 % of every actuator limit, keeps its lowest natural frequency over
# the cycle's poses at or above 9 Hz (the gears' stiffness in series with the tubes' bending,
# modes.h) and lets the tool give by at most 2.5 mm under gravity (the gears' torsion and the
# tubes' bending, stiffness.h). The task is held: for every design the joint trajectory is solved
# again by inverse kinematics, so the arm must still reach every point (a design that cannot is
# refused). Lengths, diameters and walls change each tube's mass, COM, inertia and bending
# stiffness together; a wall may not exceed half its diameter (the model refuses such a design).
variables:
  - {path: shoulder.length,         min: 0.6,    max: 1.2}    # m (dh a)
  - {path: elbow.length,            min: 0.5,    max: 1.0}    # m
  - {path: shoulder.outer_diameter, min: 0.03,   max: 0.12}   # m
  - {path: shoulder.wall,           min: 0.0015, max: 0.008}  # m
  - {path: elbow.outer_diameter,    min: 0.03,   max: 0.10}   # m
  - {path: elbow.wall,              min: 0.0015, max: 0.006}  # m
objective: min_mass
constraints:
  margin: 0.1
  frequency_min: 9         # Hz
  deflection_max: 0.0025   # m
algorithm: cobyla
starts: 2
max_evaluations: 1000
