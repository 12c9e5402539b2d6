name: Delta II 7920-class, second stage steered by a 17-node pitch and yaw table
description: >
  examples/delta2/mission.yaml at the optimum of examples/optimize/delta2_max_payload.yaml
  (payload 3,629.3 kg, kick, core pitch rate, coast attitude, second burn, azimuth and launch
  time as found there), with the first second-stage burn steered by a table of yaw and pitch
  from local NED at 17 instants instead of the linear tangent law. The starting point of
  examples/optimize/delta2_steering_table.yaml, which frees the 34 table values and the burn's
  duration.
include: [../delta2/vehicle.yaml]

environment:
  earth: wgs84
  gravity: j2
  atmosphere: us76
  wind: none
  rotation_angle_at_epoch: 10.01279 deg

launch:
  site: {latitude: 28.447 deg, longitude: -80.565 deg, altitude: 10 m}   # Cape Canaveral SLC-17
  azimuth: 67.066 deg

simulation:
  dof: 3
  integrator: {method: rk4, step: 0.5 s}
  output: {interval: 1 s}
  max_time: 6000 s
  event_tolerance: 1e-9 s

phase_defaults:
  control: {ideal_torque: {natural_frequency: 2 rad/s, damping_ratio: 0.7}}

set:
  "vehicle.items[0].mass": 3629.29 kg

phases:
  - name: lift_off
    ignite: [rs27a, gem_a1_motor, gem_a2_motor, gem_a3_motor, gem_b1_motor, gem_b2_motor, gem_b3_motor]
    aerodynamics: with_boosters
    guidance: vertical_rise
    end: {time_in_phase: 5 s}

  # Kick, then hold until gravity has turned the velocity onto the body axis (alpha_p back to
  # zero), so that the gravity turn starts at zero incidence.
  - name: pitch_over
    aerodynamics: with_boosters
    guidance: {pitch_kick: {angle: 5.2207 deg, rate: 1 deg/s}}
    end: {variable: {name: alpha_p_rad, value: 0, direction: rising}}

  - name: ground_lit_boost
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {burnout: gem_a1_motor}          # all six share one curve: they burn out together

  - name: ground_lit_tail_off
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {time_in_phase: 2.2 s}

  - name: air_lit_ignition
    ignite: [gem_air_1_motor, gem_air_2_motor, gem_air_3_motor]
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {time_in_phase: 0.5 s}

  - name: jettison_group_a
    jettison: [gem_a1, gem_a2, gem_a3]
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {time_in_phase: 1 s}

  - name: air_lit_boost
    jettison: [gem_b1, gem_b2, gem_b3]
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {burnout: gem_air_1_motor}

  - name: air_lit_tail_off
    aerodynamics: with_boosters
    guidance: gravity_turn
    end: {time_in_phase: 2 s}

  - name: core_alone
    jettison: [gem_air_1, gem_air_2, gem_air_3]
    aerodynamics: core_only
    guidance: {pitch_rate: {rate: -0.44311 deg/s}}
    end: {burnout: rs27a}                 # main-engine cut-off at depletion

  - name: stage_separation
    jettison: [core]
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 8 s}

  # The fairing goes with second-stage ignition (above 110 km, a few Pa).
  - name: stage2_burn1
    ignite: [aj10]
    jettison: [fairing]
    # Attitude from local NED by a 17-node table (every 26.25 s of the burn), linear between
    # nodes and held after the last; starting values: the attitude the linear tangent law of
    # delta2_max_payload.yaml's optimum flies.
    guidance:
      euler_angles:
        reference: local_ned
        ends: hold
        times: [0 s, 26.25 s, 52.5 s, 78.75 s, 105 s, 131.25 s, 157.5 s, 183.75 s, 210 s, 236.25 s, 262.5 s, 288.75 s, 315 s, 341.25 s, 367.5 s, 393.75 s, 420 s]
        yaw: [69.63 deg, 70.26 deg, 70.94 deg, 71.64 deg, 72.37 deg, 73.12 deg, 73.9 deg, 74.71 deg, 75.54 deg, 76.41 deg, 77.3 deg, 78.24 deg, 79.2 deg, 80.21 deg, 81.25 deg, 82.34 deg, 83.47 deg]
        pitch: [5.54 deg, 4.95 deg, 4.36 deg, 3.79 deg, 3.24 deg, 2.73 deg, 2.25 deg, 1.82 deg, 1.44 deg, 1.1 deg, 0.82 deg, 0.61 deg, 0.45 deg, 0.37 deg, 0.36 deg, 0.43 deg, 0.59 deg]
    end: {time_in_phase: 420.17 s}

  - name: coast
    cut_off: [aj10]
    guidance: {hold_attitude: {yaw: 77.2486 deg, pitch: -89 deg}}
    # Vacuum, no thrust: long steps are exact enough, with a slow attitude loop (the stage's
    # cold-gas thrusters; wn h = 0.4 keeps rk4 well inside its stability limit of 2.8).
    integrator: {step: 2 s}
    control: {ideal_torque: {natural_frequency: 0.2 rad/s, damping_ratio: 0.7}}
    end: {apogee: true}

  - name: stage2_burn2
    ignite: [aj10]
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 6.7434 s}
