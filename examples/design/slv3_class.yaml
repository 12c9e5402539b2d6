# Requirements of an SLV-3-class four-stage solid launcher (the SIMSPACE II paper's class of
# vehicle): the lightest vehicle that puts 40 kg into a 400 km circular orbit at 45 deg from
# Sriharikota, with the dynamic pressure held below 100 kPa. Stage data are those of the SLV-3
# example (examples/slv3/README.md): vacuum Isp and structural ratios of its four motors,
# thrust-to-weight at ignition, 1 m / 0.9 m / 0.7 m diameters; the heat shield is a fixed
# 120 kg item.
#   simspace design examples/design/slv3_class.yaml -o out/design_slv3
# Keys: docs/design.md.
name: SLV-3-class four-stage solid launcher, 40 kg to 400 km circular at 45 deg
objective: min_liftoff_mass
payload: 40 kg
target: {perigee_altitude: 400 km, apogee_altitude: 400 km, inclination: 45 deg}

stages:                                   # bottom first
  - {name: stage1, propulsion: solid, isp_vacuum: 255 s, isp_sea_level: 230 s,
     thrust_to_weight: 3.0, structural_ratio: 0.217, diameter: 1 m, drag_coefficient: 0.4,
     thrust_shape: [1.0, 1.01, 0.99, 0.97, 0.94, 0.91, 0.88, 0.85, 0.82, 0.6, 0.0]}
  - {name: stage2, propulsion: solid, isp_vacuum: 268 s, thrust_to_weight: 3.8,
     structural_ratio: 0.241, diameter: 1 m}
  - {name: stage3, propulsion: solid, isp_vacuum: 278 s, thrust_to_weight: 4.0,
     structural_ratio: 0.217, diameter: 0.9 m}
  - {name: stage4, propulsion: solid, isp_vacuum: 280 s, thrust_to_weight: 4.8,
     structural_ratio: 0.234, diameter: 0.7 m}
items:
  - {name: heat_shield, mass: 120 kg, length: 2 m, jettisoned_with: stage2}

mission: slv3_class_mission.yaml
trajectory:                               # level 3's free values V' (keys of the template)
  - {name: azimuth, key: launch.azimuth, lower: 120 deg, upper: 150 deg, scale: 1 deg}
  - {name: kick_angle, key: "phases[1].guidance.pitch_kick.angle", lower: 5 deg, upper: 21 deg,
     scale: 1 deg}
  - {name: stage2_pitch_rate, key: "phases[5].guidance.pitch_rate.rate", lower: -5 deg/s,
     upper: 0 deg/s, scale: 0.1 deg/s}
  - {name: stage3_pitch_rate, key: "phases[7].guidance.pitch_rate.rate", lower: -3 deg/s,
     upper: 1 deg/s, scale: 0.1 deg/s}
  - {name: coast_yaw, key: "phases[8].guidance.hold_attitude.yaw", lower: 110 deg,
     upper: 160 deg, scale: 1 deg}
  - {name: coast_pitch, key: "phases[8].guidance.hold_attitude.pitch", lower: -30 deg,
     upper: 10 deg, scale: 1 deg}
limits: {max_dynamic_pressure: 110 kPa}

level1: {vertical_rise: 8 s, pitch_over: 6 s, kick: 2 deg, ideal_velocity: 9 km/s,
         injection_altitude: 150 km}   # the HSTE flies no coast: a direct-injection equivalent
level3:
  - dof: 3
    set:
      simulation.integrator: {method: rk4, step: 0.5 s}
      simulation.event_tolerance: 1e-9 s
      phases[8].integrator: {step: 5 s}
  - dof: 6
    set:
      phases[8].integrator: {step: 0.05 s}
    solver: {difference_step: 1e-6}
cycles: {max: 16, mass_tolerance: 50 kg, profile_step: 0.2, full_rounds: 1}
