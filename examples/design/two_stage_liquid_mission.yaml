# Mission template of two_stage_liquid.yaml (simspace design, docs/design.md): a two-stage
# liquid launcher from Cape Canaveral into a 600 km circular orbit at 35 deg with a coast and a
# second burn, written against the vehicle the design writes beside it (stages stage1, stage2,
# motors stage1_motor, stage2_motor, items payload and fairing, aerodynamics stack1, stack2).
# Vertical rise, pitch kick, gravity turn to first-stage burnout, separation, a first upper-stage
# burn guided (explicit guidance, docs/guidance.md) to a 185 x 600 km transfer orbit, a coast to
# its apogee, and a second burn guided to circularise. The guidance finds the burn times; the
# design chooses the kick, the azimuth and the masses.
include: [vehicle.yaml]

environment: {earth: wgs84, gravity: j2, atmosphere: us76, wind: none}

launch:
  site: {latitude: 28.447 deg, longitude: -80.565 deg, altitude: 10 m}
  azimuth: 68 deg

simulation:
  dof: 6
  integrator: {method: rk4, step: 0.02 s}
  output: {interval: 2 s}
  max_time: 6000 s
  event_tolerance: 1e-6 s

phase_defaults:
  control: {ideal_torque: {natural_frequency: 2 rad/s, damping_ratio: 0.7}}

phases:
  - name: lift_off
    ignite: [stage1_motor]
    aerodynamics: stack1
    guidance: vertical_rise
    end: {time_in_phase: 8 s}

  - name: pitch_over
    aerodynamics: stack1
    guidance: {pitch_kick: {angle: 5 deg, rate: 1 deg/s}}
    end: {time_in_phase: 10 s}

  - name: gravity_turn
    aerodynamics: stack1
    guidance: gravity_turn
    events:
      - {when: {altitude: {value: 110 km, direction: rising}}, jettison: [fairing]}
    end: {burnout: stage1_motor}

  - name: separation
    jettison: [stage1]
    aerodynamics: stack2
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 4 s}

  - name: burn1
    ignite: [stage2_motor]
    guidance:
      explicit:
        target: {perigee_altitude: 185 km, apogee_altitude: 600 km, inclination: 35 deg,
                 apsides: flown}
        cycle: 1 s
    end: {guidance: cutoff}

  - name: coast
    guidance: prograde
    integrator: {step: 2 s}
    control: {ideal_torque: {natural_frequency: 0.2 rad/s, damping_ratio: 0.7}}
    end: {apogee: true}

  - name: burn2
    ignite: [stage2_motor]
    guidance:
      explicit:
        target: {perigee_altitude: 600 km, apogee_altitude: 600 km, inclination: 35 deg}
        cycle: 1 s
    end: {guidance: cutoff}
