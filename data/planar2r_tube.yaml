# Planar 2R arm in a vertical plane (x-y, y up) built from aluminium tubes, the geometry of
# data/planar2r_point.yaml (l1 = 1.0 m, l2 = 0.8 m, so trajectories/planar2r_pick_place.csv and
# its tool points apply) carrying a 2 kg payload. Each link is a hollow tube along its DH
# segment (80 mm x 4 mm to start), whose mass, COM, inertia and bending stiffness follow from its
# dimensions; the design study data/planar2r_tube_design.yaml varies them.
#
# Gears (their catalogue mass is carried by the previous link; their torsional stiffness sets
# the arm's lowest natural frequency with the tubes' bending): [HD-SHG] Harmonic Drive AG,
# "Engineering Data SHG-2UH/2SO/2SH Units", doc 1021387, 12/2018, rating table and torsional
# stiffness table (K3, ratio >= 80), as transcribed in data/gears/harmonic_drive.csv:
#   shoulder: SHG-25-100-2UH, 57000 N m/rad, 2.1 kg, input inertia 1.07e-4 kg m^2;
#   elbow:    SHG-17-100-2UH, 16000 N m/rad, 1.0 kg, input inertia 1.93e-5 kg m^2.
# Only what the design study needs is given (no ratings: they are not checked here; see
# data/ur5e_drives.yaml for a full drive train). The actuator limits are the gears' ratings read
# as a lumped actuator: peak = the limit for repeated peak torque (204 / 70 N m), continuous =
# the rated torque (87 / 31 N m), max_speed = the maximum input speed over the ratio (5600 and
# 7300 rpm / 100 = 5.86 and 7.64 rad/s).
name: planar2r-tube
gravity: [0.0, -9.81, 0.0]
joints:
  - name: shoulder
    type: revolute
    dh: {a: 1.0, alpha: 0.0, d: 0.0, theta: 0.0}
    link:
      tube: {outer_diameter: 0.08, wall: 0.004, material: aluminium}
    gear: {type: strain_wave, ratio: 100, stiffness: 57000, mass: 2.1, input_inertia: 1.07e-4}
    actuator: {peak: 204, continuous: 87, max_speed: 5.86}
  - name: elbow
    type: revolute
    dh: {a: 0.8, alpha: 0.0, d: 0.0, theta: 0.0}
    link:
      tube: {outer_diameter: 0.08, wall: 0.004, material: aluminium}
    gear: {type: strain_wave, ratio: 100, stiffness: 16000, mass: 1.0, input_inertia: 1.93e-5}
    actuator: {peak: 70, continuous: 31, max_speed: 7.64}
payload: {mass: 2.0}
