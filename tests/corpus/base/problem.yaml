name: corpus base problem
mission: mission.yaml
design_variables:
  - {name: pitch_40s, key: "phases[0].guidance.euler_angles.pitch[2]", lower: 30 deg, upper: 70 deg, scale: 10 deg}
objective: {maximise: v_inertial, at: end, scale: 1000 m/s}
solver:
  method: nlopt:LD_SLSQP
  max_runs: 60
