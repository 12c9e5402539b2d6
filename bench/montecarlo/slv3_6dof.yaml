# The speed campaign of docs/performance.md: 10,000 dispersed 6-DOF SLV-3 flights to orbit
# with the integrator of the flight benchmarks (dopri5 1e-4, output every 100 s), no
# range-safety pass. `simspace montecarlo bench/montecarlo/slv3_6dof.yaml -o DIR -q`.
mission: ../../examples/slv3/mission.yaml
samples: 10000
seed: 1
impacts: false
runs:
  dof: 6
  set:
    simulation.integrator: {method: dopri5, step: 0.01 s, abs_tol: 1e-4, rel_tol: 1e-4}
    simulation.output: {interval: 100 s}
dispersions:
  - {key: "vehicle.stages[0].dry.mass", normal: {sd: 20 kg}}
  - {key: "vehicle.stages[1].dry.mass", normal: {sd: 10 kg}}
  - {key: "vehicle.stages[2].dry.mass", normal: {sd: 3 kg}}
  - {key: "vehicle.stages[3].dry.mass", normal: {sd: 1 kg}}
  - {key: "vehicle.stages[0].propellant.mass", truncated_normal: {sd: 40 kg, min: -120 kg, max: 120 kg}}
  - {key: "vehicle.items[0].mass", uniform: {min: -1 kg, max: 1 kg}}
  - {key: "vehicle.items[1].mass", normal: {sd: 3 kg}}
  - {key: launch.azimuth, normal: {sd: 0.1 deg}}
  - {key: "phases[1].guidance.pitch_kick.angle", normal: {sd: 0.2 deg}}
  - {key: "phases[5].guidance.pitch_rate.rate", normal: {sd: 0.02 deg/s}}
  - {key: "phases[7].guidance.pitch_rate.rate", normal: {sd: 0.01 deg/s}}
  - {key: "phases[3].end.time_in_phase", truncated_normal: {sd: 0.1 s, min: -0.3 s, max: 0.3 s}}
  - {key: "phases[6].end.time_in_phase", truncated_normal: {sd: 0.1 s, min: -0.3 s, max: 0.3 s}}
outputs:
  - {name: perigee, column: perigee_altitude, at_least: 250 km}
  - {name: apogee, column: apogee_altitude}
  - {name: inclination, column: orbit_i}
ellipses:
  - {name: orbit, x: perigee, y: apogee}
