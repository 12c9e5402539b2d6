# Mission template of slv3_class.yaml (simspace design, docs/design.md): the phases an
# SLV-3-class four-stage solid launcher flies, written against the vehicle the design writes
# beside it (stages stage1..stage4, motors stage1_motor..stage4_motor, items payload and
# heat_shield, aerodynamics stack1..stack4). Vertical rise, pitch kick, gravity turn on stage 1
# and early stage 2, a pitch programme above 45 km, heat-shield jettison with stage 2, stage 3
# on a pitch rate, a coast to apogee at a held attitude, spin-up, and the spin-stabilised
# fourth stage fired along that attitude. The values below are a first guess; level 3 chooses
# those the requirements free.
include: [vehicle.yaml]

environment: {earth: wgs84, gravity: j2, atmosphere: us76, wind: none}

launch:
  site: {latitude: 13.72 deg, longitude: 80.23 deg, altitude: 10 m}
  azimuth: 135 deg

simulation:
  dof: 6
  integrator: {method: rk4, step: 0.01 s}
  output: {interval: 1 s}
  max_time: 1200 s
  event_tolerance: 1e-6 s

phase_defaults:
  control: {ideal_torque: {natural_frequency: 4 rad/s, damping_ratio: 0.7}}

phases:
  - name: lift_off
    ignite: [stage1_motor]
    aerodynamics: stack1
    guidance: vertical_rise
    end: {time_in_phase: 2 s}

  - name: pitch_over
    aerodynamics: stack1
    guidance: {pitch_kick: {angle: 16 deg, rate: 3 deg/s}}
    end: {time_in_phase: 6 s}

  - name: gravity_turn
    aerodynamics: stack1
    guidance: gravity_turn
    end: {burnout: stage1_motor}

  - name: stage1_separation
    jettison: [stage1]
    aerodynamics: stack2
    guidance: gravity_turn
    end: {time_in_phase: 2 s}

  - name: stage2_burn
    ignite: [stage2_motor]
    aerodynamics: stack2
    guidance: gravity_turn
    end: {altitude: {value: 45 km, direction: rising}}

  - name: stage2_pitch_programme
    aerodynamics: stack2
    guidance: {pitch_rate: {rate: -1.5 deg/s}}
    end: {burnout: stage2_motor}

  - name: stage2_separation
    jettison: [stage2, heat_shield]
    guidance: {hold_attitude: phase_start}
    end: {time_in_phase: 2 s}

  - name: stage3_burn
    ignite: [stage3_motor]
    guidance: {pitch_rate: {rate: -0.4 deg/s}}
    end: {burnout: stage3_motor}

  - name: coast
    guidance: {hold_attitude: {yaw: 136 deg, pitch: 0 deg}}
    end: {apogee: true}

  - name: spin_up
    guidance: {hold_attitude: phase_start, spin: 2 rev/s}
    control: {ideal_torque: {natural_frequency: {x: 12 rad/s, y: 0 rad/s, z: 0 rad/s}, damping_ratio: 0.7}}
    end: {time_in_phase: 5 s}

  - name: stage4_burn
    jettison: [stage3]
    ignite: [stage4_motor]
    guidance: {hold_attitude: phase_start, spin: 2 rev/s}
    control: none
    end: {burnout: stage4_motor}
