name: corpus base mission
include: [vehicle.yaml]
environment:
  earth: wgs84
  gravity: j2
  atmosphere: us76
  wind: none
launch:
  site: {latitude: 28.5 deg, longitude: -80.6 deg, altitude: 0 m}
  azimuth: 90 deg
initial:
  attitude: {yaw: 90 deg, pitch: 90 deg, roll: 0 deg}
simulation:
  dof: 3
  integrator: {method: rk4, step: 0.05 s}
  output: {interval: 1 s}
  max_time: 600 s
phases:
  - name: stage1_burn
    ignite: [motor1]
    aerodynamics: body
    guidance:
      euler_angles:
        times: [0 s, 5 s, 40 s]
        yaw: [90 deg, 90 deg, 90 deg]
        pitch: [90 deg, 88 deg, 50 deg]
    end: {burnout: motor1}
  - name: stage2_burn
    jettison: [stage1, fairing]
    ignite: [motor2]
    aerodynamics: body
    guidance: gravity_turn
    end: {burnout: motor2}
