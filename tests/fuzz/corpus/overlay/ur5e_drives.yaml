bus: {voltage: 48, capacitance: 0.002, max_voltage: 56}
joints:
  shoulder_pan_joint: &big
    gear:                           # [HD-SHG] SHG-25-100-2UH
      type: strain_wave
      ratio: 100
      efficiency: 0.75              # assumed
      input_inertia: 1.07e-4        # kg m^2
      stiffness: 5.7e4              # N m/rad, K3 (ratio >= 80)
      mass: 2.10
      rated_torque: 87
      rated_input_speed: "2000 rpm"
      rated_life: 10000             # h, L10
      life_exponent: 3
      repeated_peak: 204
      average_torque_limit: 140
      momentary_peak: 369
      max_input_speed: "5600 rpm"
      max_average_input_speed: "3500 rpm"
    bearing:                        # [HD-SHG] table 23.1, size 25 (each load with the other two zero)
      offset: 0.03                  # assumed
      max_tilting_moment: 258
      max_axial_load: 4657
      max_radial_load: 3120
    motor:                          # [KOLL-TBM] TBM(S)-6025-A
      continuous_torque: 0.706
      peak_torque: 2.56
      rotor_inertia: 2.52e-5
      mass: 0.377
    brake: {holding_torque: 2.5, engage_time: 0.015, inertia: 1.1e-6, mass: 0.35}  # [BR-8JSA] size 3, [MAYR-8982]
    drive: {bus_voltage: 48, peak_current: 21.3, continuous_current: 5.70}  # [KOLL-TBM] the motor's currents
  shoulder_lift_joint: *big
  elbow_joint: *big
  wrist_1_joint: &small
    gear:                           # [HD-SHG] SHG-14-100-2UH
      type: strain_wave
      ratio: 100
      efficiency: 0.70              # assumed
      input_inertia: 0.091e-4
      stiffness: 0.71e4
      mass: 0.71
      rated_torque: 10
      rated_input_speed: "2000 rpm"
      rated_life: 10000
      life_exponent: 3
      repeated_peak: 36
      average_torque_limit: 14
      momentary_peak: 70            # one transcription of the CSG table gives 58: check the PDF
      max_input_speed: "8500 rpm"
    bearing:                        # [HD-SHG] table 23.1, size 14
      offset: 0.025                 # assumed
      max_tilting_moment: 74
      max_axial_load: 1239
      max_radial_load: 830
    motor:                          # [MAXON] EC 45 flat 70 W, 48 V
      torque_constant: 0.0808
      back_emf_constant: 0.0809
      resistance: 3.07
      inductance: 1.21e-3
      continuous_torque: 0.112
      max_speed: "10000 rpm"
      rotor_inertia: 1.81e-5
      thermal_resistance: 9.19
      thermal_time_constant: 43.1
      max_winding_temperature: 125
    brake: {holding_torque: 1.42, engage_time: 0.015, inertia: 1.1e-6, mass: 0.27} # [BR-8JSA] size 2, [MAYR-8982]
    drive: {bus_voltage: 48, peak_current: 5, continuous_current: 1.41}   # assumed; 1.41 A [MAXON]
  wrist_2_joint: *small
  wrist_3_joint: *small
