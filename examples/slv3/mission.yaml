name: SLV-3-class four-stage solid launcher, Rohini-class payload to low orbit
description: >
  An SLV-3-class ascent from Sriharikota (vehicle data and sources: vehicle.yaml and README.md).
  Vertical rise, a pitch kick, a gravity turn through the atmosphere (zero incidence) on stage
  1 and early stage 2, a stored pitch programme above 45 km, heat-shield jettison with stage 2,
  a coast to apogee with stage 3 attached, spin-up, and the spin-stabilised fourth stage fired
  along the held apogee attitude into a low elliptical orbit (the real RS-1 orbit was
  305 x 919 km at 44.7 deg; this mission gives 314 x 887 km at 44.9 deg in 6-DOF,
  312 x 900 km at 45.0 deg in 3-DOF, injection at 414 s). 6-DOF with an ideal
  attitude torquer standing in for the SITVC and reaction control of stages 1-3; the fourth
  stage flies free, held by its spin. The same file flies in 3-DOF with
  `simspace run examples/slv3/mission.yaml --dof 3` (control laws are then unused).
include: [vehicle.yaml]

environment:
  earth: wgs84
  gravity: j2
  atmosphere: us76
  wind: none

launch:
  # Sriharikota (SHAR), approximate pad position.
  site: {latitude: 13.72 deg, longitude: 80.23 deg, altitude: 10 m}
  # sin(Az) = cos(i) / cos(lat) for the RS-1 inclination 44.7 deg: 47.0 or 133.0 deg; the
  # south-east branch over the Bay of Bengal is taken (an assumption).
  azimuth: 135 deg

simulation:
  dof: 6
  integrator: {method: rk4, step: 0.01 s}
  output: {interval: 1 s}
  max_time: 1200 s
  event_tolerance: 1e-6 s

# Attitude control of the 6-DOF runs: an ideal torquer (M = I (wn^2 e + 2 zeta wn de)), a
# stand-in for stage 1's secondary-injection TVC and fin tips and the reaction control of
# stages 2 and 3.
#
# The pitch programme is not SLV-3 data: the kick (16 deg at 3 deg/s from 2 s, held until
# alpha_p is back to zero at 12.5 s) and the pitch rates of stages 2 (-2.2 deg/s above 45 km)
# and 3 (-0.4 deg/s) were chosen here so that the coast apogee, where the fourth stage fires,
# lies near the RS-1 perigee (~310 km) and the apogee near 900 km (the kick angle and the
# stage-2 rate solved by `simspace optimize` in 3-DOF, then rounded), and the azimuth so that
# the inclination is near 44.7 deg. The kick is flown while the dynamic pressure is low: the
# largest q alpha is 6.5e4 Pa deg, at 8 s; max q is 105 kPa at 32 s; the heat shield goes at
# 87 km (q = 22 Pa).
# Entries every phase takes unless it writes its own.
phase_defaults:
  control: {ideal_torque: {natural_frequency: 4 rad/s, damping_ratio: 0.7}}

phases:
  - name: lift_off
    ignite: [stage1_motor]
    aerodynamics: slv3_full
    guidance: vertical_rise
    end: {time_in_phase: 2 s}                    # clear of the launcher

  # The kick tilts the nose below the velocity (alpha_p < 0); the attitude is then held until
  # gravity has turned the velocity onto the body axis, so that the gravity turn begins at zero
  # incidence, without a step in its command.
  - name: pitch_over
    aerodynamics: slv3_full
    guidance: {pitch_kick: {angle: 16 deg, rate: 3 deg/s}}
    end: {variable: {name: alpha_p_rad, value: 0, direction: rising}}

  - name: gravity_turn
    aerodynamics: slv3_full
    guidance: gravity_turn                       # zero incidence to the relative wind
    end: {burnout: stage1_motor}

  - name: stage1_separation
    jettison: [stage1]
    aerodynamics: slv3_upper
    guidance: gravity_turn
    end: {time_in_phase: 2 s}

  - name: stage2_burn
    ignite: [stage2_motor]
    aerodynamics: slv3_upper
    guidance: gravity_turn
    end: {altitude: {value: 45 km, direction: rising}}

  # Above 45 km (dynamic pressure below ~3 kPa) the stored pitch programme takes over.
  - name: stage2_pitch_programme
    aerodynamics: slv3_upper
    guidance: {pitch_rate: {rate: -2.2 deg/s}}
    end: {burnout: stage2_motor}

  - name: stage2_separation
    jettison: [stage2, heat_shield]
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 2 s}

  - name: stage3_burn
    ignite: [stage3_motor]
    guidance: {pitch_rate: {rate: -0.4 deg/s}}
    end: {burnout: stage3_motor}

  # Stage 3 stays on through the coast: its reaction control holds the attitude and it carries
  # the spin table; it is dropped when the fourth stage fires.
  - name: coast
    guidance: gravity_turn                       # nose along the velocity, horizontal at apogee
    end: {apogee: true}

  - name: spin_up
    guidance: {hold_attitude: phase_start, spin: 2 rev/s}
    # Spin motors: a roll torque only. The transverse axes are left free: a transverse PD
    # loop slower than the spin destabilises the nutation (tried: it diverges in 2 s).
    control: {ideal_torque: {natural_frequency: {x: 12 rad/s, y: 0 rad/s, z: 0 rad/s}, damping_ratio: 0.7}}
    end: {time_in_phase: 5 s}

  - name: stage4_burn
    jettison: [stage3]
    ignite: [stage4_motor]
    guidance: {hold_attitude: phase_start, spin: 2 rev/s}   # the 3-DOF attitude; 6-DOF flies free
    control: none                                # spin-stabilised, no control
    end: {burnout: stage4_motor}

# Range safety (docs/range-safety.md): the vacuum and drag-included IIP of every trajectory row,
# and the ballistic flights of the spent stages and the heat shield (their `debris:` drag is in
# vehicle.yaml) to impacts.csv, summary.json and ground_track.geojson / .kml.
range_safety:
  iip: {vacuum: true, drag: true}
  impacts: true
  # The IIP must stay within 125-145 deg of azimuth from the pad beyond the launch area, out
  # to where it passes south of Sri Lanka; it and every spent part must stay off Sri Lanka
  # (a coarse outline of the island). docs/range-safety.md, "Zones".
  corridors:
    - {name: bay_of_bengal, azimuth: {min: 125 deg, max: 145 deg}, from_range: 10 km,
       until_range: 1500 km}
  keep_out:
    - name: sri_lanka
      polygon: [[9.8 deg, 80.0 deg], [9.0 deg, 81.3 deg], [7.5 deg, 82.0 deg], [6.0 deg, 81.9 deg],
                [5.9 deg, 80.5 deg], [6.5 deg, 79.8 deg], [8.3 deg, 79.7 deg], [9.8 deg, 80.0 deg]]
  # The spent first stage must come down in a box of sea off the coast, 30-70 km from the pad.
  drop_zones:
    - name: stage1_box
      part: stage1
      polygon: [[13.2 deg, 80.4 deg], [13.2 deg, 80.8 deg], [13.6 deg, 80.8 deg],
                [13.6 deg, 80.4 deg], [13.2 deg, 80.4 deg]]
  # Casualty expectation over an illustrative population grid around the pad (population.csv),
  # for the spent parts and for a failure anywhere along the flight (2 % over the flight, 20 m^2
  # of debris dispersed by 2 km about the IIP).
  population: {file: population.csv}
  failure: {probability: 0.02, debris_area: 20 m^2, sigma: 2 km}
