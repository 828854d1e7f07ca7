joints:
  - name: a
    type: revolute
    dh: {a: 0.5}
    link:
      tube: {outer_diameter: 0.05, wall: 0.002, material: {density: 1550, youngs_modulus: 1.2e11}}
      add: [{mass: 0.7, com: [-0.1, 0, 0.02], inertia: [1e-3, 2e-3, 3e-3, 0, 0, 0]}]
