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
