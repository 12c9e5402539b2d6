name: Delta II 7920-class, two-burn ascent to a 600 km circular orbit at 35 deg, guided from the core
description: >
  The guided Delta II mission of mission_guided.yaml with the explicit guidance engaged
  already in the core's burn, above 120 km, looking across the staging to the second stage's
  first burn (docs/guidance.md, "Multi-stage guidance"): from its first cycle the guidance
  predicts the core's burn to depletion, the 8 s separation coast with the core dropped, and
  the second stage's burn to its cut-off, and steers the core so that the whole ascent
  reaches the 185 x 600 km transfer orbit. The coast to apogee and the circularisation at
  600 km follow as in mission_guided.yaml.
include: [vehicle.yaml]

environment:
  earth: wgs84
  gravity: j2
  atmosphere: us76
  wind: none
  # Earth rotation angle at t = 0: with the launch site it fixes the plane's right ascension,
  # so it stands for the launch time (1 deg = 239.3 s).
  rotation_angle_at_epoch: 0 deg

launch:
  site: {latitude: 28.447 deg, longitude: -80.565 deg, altitude: 10 m}   # Cape Canaveral SLC-17
  # sin(Az) = cos(i) / cos(lat) for i = 35 deg: 68.7 deg (north-east branch), before the
  # earth's rotation is accounted for.
  azimuth: 68.7 deg

simulation:
  dof: 6
  integrator: {method: rk4, step: 0.02 s}
  output: {interval: 1 s}
  max_time: 6000 s
  event_tolerance: 1e-6 s

phase_defaults:
  control: {ideal_torque: {natural_frequency: 2 rad/s, damping_ratio: 0.7}}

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
    guidance: {pitch_kick: {angle: 12 deg, rate: 1 deg/s}}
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
    guidance: {pitch_rate: {rate: -0.35 deg/s}}
    end: {altitude: {value: 120 km, direction: rising}}

  - name: core_guided
    # The fairing goes when the free-molecular heat flux rho v^3 / 2 falls below the usual
    # limit (~106 km: already met when the phase starts, so it goes at its start).
    events:
      - {when: {heat_flux: {value: 1135 W/m^2, direction: falling}}, jettison: [fairing]}
    aerodynamics: core_only
    guidance:
      explicit:
        # The same target as stage2_burn1's, through its burn: the core flies the first part
        # of the guided ascent.
        target: {perigee_altitude: 185 km, apogee_altitude: 600 km, inclination: 35 deg,
                 apsides: flown}
        cycle: 1 s
        through: stage2_burn1
    end: {burnout: rs27a}                 # main-engine cut-off at depletion

  - name: stage_separation
    jettison: [core]
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 8 s}

  - name: stage2_burn1
    ignite: [aj10]
    guidance:
      explicit:
        # apsides: flown aims the osculating orbit at cut-off so that the coast, in the J2
        # field, reaches its apogee at 600 km (osculating 185 x 600 km would reach 596.3 km).
        target: {perigee_altitude: 185 km, apogee_altitude: 600 km, inclination: 35 deg,
                 apsides: flown}
        cycle: 1 s
    end: {guidance: cutoff}

  - name: coast
    guidance: prograde
    # Vacuum, no thrust: long steps are exact enough, with a slow attitude loop (the stage's
    # cold-gas thrusters; wn h = 0.4 keeps rk4 well inside its stability limit of 2.8).
    integrator: {step: 2 s}
    control: {ideal_torque: {natural_frequency: 0.2 rad/s, damping_ratio: 0.7}}
    end: {apogee: true}

  - name: stage2_burn2
    ignite: [aj10]
    guidance:
      explicit:
        target: {perigee_altitude: 600 km, apogee_altitude: 600 km, inclination: 35 deg}
        cycle: 1 s
    end: {guidance: cutoff}

# Range safety (docs/range-safety.md): the vacuum IIP of every trajectory row and the ballistic
# flights of the nine boosters, the core and the fairing (their `debris:` drag is in
# vehicle.yaml) to impacts.csv, summary.json and ground_track.geojson / .kml.
range_safety:
  iip: {vacuum: true, drag: true}
  impacts: true
  # The IIP must stay within 50-90 deg of azimuth from the pad beyond the launch area, out to
  # 1,000 km; it and every spent part must stay off the Bahamas (a coarse box round the
  # islands). docs/range-safety.md, "Zones".
  corridors:
    - {name: atlantic, azimuth: {min: 50 deg, max: 90 deg}, from_range: 10 km, until_range: 1000 km}
  keep_out:
    - name: bahamas
      polygon: [[27.3 deg, -79.3 deg], [27.3 deg, -76.5 deg], [23.5 deg, -73.0 deg],
                [20.9 deg, -73.0 deg], [22.5 deg, -78.3 deg], [27.3 deg, -79.3 deg]]
