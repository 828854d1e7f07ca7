# Design study for data/planar2r_tube.yaml on trajectories/planar2r_pick_place_200hz.csv:
#
#   torquesize optimize data/planar2r_tube.yaml trajectories/planar2r_pick_place_200hz.csv \
#     --design data/planar2r_tube_design.yaml -o planar2r_tube_light.yaml
#
# The lightest pair of aluminium tubes that still carries the 2 kg payload through the cycle
# within 90 % of every actuator limit, keeps the lowest natural frequency over the cycle's poses
# at or above 9 Hz (the gears' stiffness in series with the tubes' bending, modes.h) and lets the
# tool give by at most 2.5 mm under gravity (gears' torsion and tubes' bending, stiffness.h).
# Diameters and walls change each tube's mass, COM, inertia and bending stiffness together; a
# wall may not exceed half its diameter (the model refuses such a design).
variables:
  - {path: shoulder.outer_diameter, min: 0.03, max: 0.12}   # m
  - {path: shoulder.wall,           min: 0.0015, max: 0.008} # m
  - {path: elbow.outer_diameter,    min: 0.03, max: 0.10}   # m
  - {path: elbow.wall,              min: 0.0015, max: 0.006} # m
objective: min_mass
constraints:
  margin: 0.1
  frequency_min: 9         # Hz
  deflection_max: 0.0025   # m
algorithm: cobyla
starts: 2
max_evaluations: 600
