# Mission template of design.yaml (simspace design): a two-stage liquid launcher flown into a
# low orbit, the upper stage on explicit guidance; the vehicle (stages stage1, stage2, motors stage1_motor, stage2_motor, items
# payload, aerodynamics stack1, stack2) is the one the design writes beside it.
include: [vehicle.yaml]
environment: {earth: wgs84, gravity: j2, atmosphere: us76, wind: none}
launch:
  site: {latitude: 28.5 deg, longitude: -80.6 deg, altitude: 0 m}
  azimuth: 90 deg
simulation:
  dof: 3
  integrator: {method: rk4, step: 0.1 s}
  output: {interval: 5 s}
  max_time: 900 s
phase_defaults:
  control: {ideal_torque: {natural_frequency: 2 rad/s, damping_ratio: 0.7}}
phases:
  - {name: rise, ignite: [stage1_motor], aerodynamics: stack1, guidance: vertical_rise,
     end: {time_in_phase: 10 s}}
  - {name: kick, aerodynamics: stack1, guidance: {pitch_kick: {angle: 6 deg, rate: 1 deg/s}},
     end: {time_in_phase: 10 s}}
  - {name: turn, aerodynamics: stack1, guidance: gravity_turn, end: {burnout: stage1_motor}}
  - name: upper
    jettison: [stage1]
    ignite: [stage2_motor]
    aerodynamics: stack2
    guidance:
      explicit:
        target: {perigee_altitude: 200 km, apogee_altitude: 200 km, inclination: 30 deg}
        cycle: 1 s
    end: {guidance: cutoff}
