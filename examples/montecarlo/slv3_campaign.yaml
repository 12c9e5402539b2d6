# A Monte Carlo campaign of the SLV-3-class mission (examples/slv3), flown in 3-DOF:
#   simspace montecarlo examples/montecarlo/slv3_campaign.yaml -o out/slv3_mc
# Each dispersion is an offset from the mission's own value of its key (docs/montecarlo.md).
# The magnitudes are illustrative engineering values, not SLV-3 data.
name: SLV-3-class dispersions
mission: ../slv3/mission.yaml
samples: 1000
seed: 19800718
runs:
  dof: 3
  set:
    # A constant wind for the wind dispersions below (the mission flies without wind).
    environment.wind: {constant: {speed: 5 m/s, from: 270 deg}}
    # Thrust scales of the four solid motors, dispersed below (1: the nominal curves).
    vehicle.stages[0].motors[0].thrust_scale: 1
    vehicle.stages[1].motors[0].thrust_scale: 1
    vehicle.stages[2].motors[0].thrust_scale: 1
    vehicle.stages[3].motors[0].thrust_scale: 1
    # Density and aerodynamic coefficient multipliers, dispersed below (1: the nominal models).
    environment.density_scale: 1
    vehicle.aerodynamics[slv3_full].axial_scale: 1
    vehicle.aerodynamics[slv3_full].normal_scale: 1

dispersions:
  # Masses: dry structure of each stage, propellant loads, payload, heat shield.
  - {name: stage1_dry_mass, key: "vehicle.stages[0].dry.mass", normal: {sd: 20 kg}}
  - {name: stage2_dry_mass, key: "vehicle.stages[1].dry.mass", normal: {sd: 10 kg}}
  - {name: stage3_dry_mass, key: "vehicle.stages[2].dry.mass", normal: {sd: 3 kg}}
  - {name: stage4_dry_mass, key: "vehicle.stages[3].dry.mass", normal: {sd: 1 kg}}
  - {name: stage1_propellant, key: "vehicle.stages[0].propellant.mass",
     truncated_normal: {sd: 40 kg, min: -120 kg, max: 120 kg}}
  - {name: stage4_propellant, key: "vehicle.stages[3].propellant.mass",
     truncated_normal: {sd: 1.5 kg, min: -4 kg, max: 4 kg}}
  - {name: payload_mass, key: "vehicle.items[0].mass", uniform: {min: -1 kg, max: 1 kg}}
  - {name: heat_shield_mass, key: "vehicle.items[1].mass", normal: {sd: 3 kg}}
  # Burn rate of each solid motor (grain temperature): thrust and flow by k at the same
  # total impulse, the burn lasting 1/k as long (docs/mission-format.md, thrust_scale).
  - {name: stage1_thrust_scale, key: "vehicle.stages[0].motors[0].thrust_scale", normal: {sd: 0.01}}
  - {name: stage2_thrust_scale, key: "vehicle.stages[1].motors[0].thrust_scale", normal: {sd: 0.01}}
  - {name: stage3_thrust_scale, key: "vehicle.stages[2].motors[0].thrust_scale", normal: {sd: 0.01}}
  - {name: stage4_thrust_scale, key: "vehicle.stages[3].motors[0].thrust_scale", normal: {sd: 0.01}}
  # Atmospheric density and the full vehicle's axial and normal force coefficients.
  - {name: density_scale, key: environment.density_scale, normal: {sd: 0.05}}
  - {name: axial_force_scale, key: "vehicle.aerodynamics[slv3_full].axial_scale",
     normal: {sd: 0.05}}
  - {name: normal_force_scale, key: "vehicle.aerodynamics[slv3_full].normal_scale",
     normal: {sd: 0.05}}
  # CG offset of the first stage's dry structure (a 6-DOF effect; 3-DOF flies the point mass).
  - {name: stage1_dry_cg, key: "vehicle.stages[0].dry.cg.x", normal: {sd: 0.05 m}}
  # Launch azimuth and the steering programme (kick angle, stage-2 and stage-3 pitch rates).
  - {name: azimuth, key: launch.azimuth, normal: {sd: 0.1 deg}}
  - {name: kick_angle, key: "phases[1].guidance.pitch_kick.angle", normal: {sd: 0.2 deg}}
  - {name: stage2_pitch_rate, key: "phases[5].guidance.pitch_rate.rate", normal: {sd: 0.02 deg/s}}
  - {name: stage3_pitch_rate, key: "phases[7].guidance.pitch_rate.rate", normal: {sd: 0.01 deg/s}}
  # Separation and ignition delays: the coast between stage-1 burnout and stage-2 ignition,
  # and between stage-2 burnout and stage-3 ignition.
  - {name: stage2_ignition_delay, key: "phases[3].end.time_in_phase",
     truncated_normal: {sd: 0.1 s, min: -0.3 s, max: 0.3 s}}
  - {name: stage3_ignition_delay, key: "phases[6].end.time_in_phase",
     truncated_normal: {sd: 0.1 s, min: -0.3 s, max: 0.3 s}}
  # Wind speed and direction.
  - {name: wind_speed, key: environment.wind.constant.speed,
     truncated_normal: {sd: 3 m/s, min: -5 m/s, max: 10 m/s}}
  - {name: wind_from, key: environment.wind.constant.from, uniform: {min: -45 deg, max: 45 deg}}

# The first stage's dry mass and its propellant load are cast together (a heavier case holds
# more propellant): their normal scores are correlated.
correlations:
  - {dispersions: [stage1_dry_mass, stage1_propellant], matrix: [[1, 0.5], [0.5, 1]]}

outputs:
  - {name: perigee, column: perigee_altitude, at_least: 250 km}
  - {name: apogee, column: apogee_altitude}
  - {name: inclination, column: orbit_i}
  - {name: injection_speed, column: v_inertial}
  - {name: injection_time, column: t}
  - {name: coast_apogee_altitude, column: altitude, at: coast}
  - {name: max_qbar, column: qbar, path: max, at_most: 115 kPa}
  - {name: max_q_alpha, column: q_alpha, path: max, phases: [pitch_over, gravity_turn]}
  - {name: stage1_drop_margin, column: range_safety.stage1_box.margin, at_least: 0 m}

ellipses:
  - {name: orbit, x: perigee, y: apogee}
  - {name: apogee_inclination, x: apogee, y: inclination}
