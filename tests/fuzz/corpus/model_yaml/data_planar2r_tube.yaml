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
