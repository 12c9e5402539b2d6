# Requirements of a two-stage liquid launcher (a Delta II-class core and upper stage without
# strap-ons): the lightest vehicle that puts 1,000 kg into a 600 km circular orbit at 35 deg
# from Cape Canaveral, with a coast to apogee and a second burn, q <= 60 kPa and 50 kg of
# propellant left. Propulsion figures are those of examples/delta2 (RS-27A-class first stage, its sea-level Isp raised to 272 s: at 265 s, T/W 1.40 at lift-off, the HSTE of level 1 finds no vehicle,
# AJ10-class upper stage), rounded; thrust-to-weight ratios and structural ratios are chosen for
# the class.
#   simspace design examples/design/two_stage_liquid.yaml -o out/design_liquid
# Keys: docs/design.md.
name: Two-stage liquid launcher, 1 t to 600 km circular at 35 deg with a coast and a second burn
objective: min_liftoff_mass
payload: 1000 kg
target: {perigee_altitude: 600 km, apogee_altitude: 600 km, inclination: 35 deg}

stages:                                   # bottom first
  - {name: stage1, propulsion: liquid, isp_vacuum: 302 s, isp_sea_level: 272 s,
     thrust_to_weight: 1.6, structural_ratio: 0.065, diameter: 2.44 m, drag_coefficient: 0.35}
  - {name: stage2, propulsion: liquid, isp_vacuum: 319 s, thrust_to_weight: 0.8,
     structural_ratio: 0.15, diameter: 2.44 m, propellant_density: 1200 kg/m^3}
items:
  - {name: fairing, mass: 500 kg, length: 6 m, jettisoned_with: stage1}

mission: two_stage_liquid_mission.yaml
trajectory:                               # level 3's free values V' (keys of the template)
  - {name: azimuth, key: launch.azimuth, lower: 50 deg, upper: 90 deg, scale: 1 deg}
  - {name: kick_angle, key: "phases[1].guidance.pitch_kick.angle", lower: 2 deg, upper: 9 deg,
     scale: 0.1 deg}
limits: {max_dynamic_pressure: 60 kPa, propellant_reserve: 50 kg}

level1: {ideal_velocity: 9 km/s,
         injection_altitude: 185 km}  # the HSTE flies no coast: a direct-injection equivalent
level3:
  - dof: 3
    set:
      simulation.integrator: {method: rk4, step: 0.1 s}
      simulation.event_tolerance: 1e-9 s
  - dof: 6
# joint: false: with the joint step the 6-DOF pass carried 969 kg where the 3-DOF one carried
# 1,000 kg (a 3 % bias the re-sizing did not close in two rounds; measured), and the design of
# cycle 1 (87,051 kg) was written; without it, 86,611 kg.
cycles: {max: 8, mass_tolerance: 20 kg, payload_tolerance: 1 kg, profile_step: 0.2, joint: false}
