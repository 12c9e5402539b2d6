name: Delta II 7920-class, free steering of the second stage's first burn (35 variables)
description: >
  A steering-table ascent of 35 design variables: the yaw and pitch (from local NED) of
  delta2_steering_table_mission.yaml's first second-stage burn at 17 instants each, linear
  between them, and that burn's duration (a free final time). The rest of the flight is the
  optimum of delta2_max_payload.yaml, payload 3,629.29 kg included. Objective: the propellant
  left at the end, i.e. the shortest first burn that, followed by the coast to apogee and the
  same 6.74 s second burn, reaches the 600 km circular orbit at 35 deg with its right ascension
  of 240 deg. The free table can do at least what the linear tangent law does, so the optimum
  carries at least the 50 kg reserve of that problem.

mission: delta2_steering_table_mission.yaml

design_variables:
  - {name: yaw_00, key: "phases[10].guidance.euler_angles.yaw[0]", lower: 49.63 deg, upper: 89.63 deg, scale: 1 deg}
  - {name: yaw_01, key: "phases[10].guidance.euler_angles.yaw[1]", lower: 50.26 deg, upper: 90.26 deg, scale: 1 deg}
  - {name: yaw_02, key: "phases[10].guidance.euler_angles.yaw[2]", lower: 50.94 deg, upper: 90.94 deg, scale: 1 deg}
  - {name: yaw_03, key: "phases[10].guidance.euler_angles.yaw[3]", lower: 51.64 deg, upper: 91.64 deg, scale: 1 deg}
  - {name: yaw_04, key: "phases[10].guidance.euler_angles.yaw[4]", lower: 52.37 deg, upper: 92.37 deg, scale: 1 deg}
  - {name: yaw_05, key: "phases[10].guidance.euler_angles.yaw[5]", lower: 53.12 deg, upper: 93.12 deg, scale: 1 deg}
  - {name: yaw_06, key: "phases[10].guidance.euler_angles.yaw[6]", lower: 53.9 deg, upper: 93.9 deg, scale: 1 deg}
  - {name: yaw_07, key: "phases[10].guidance.euler_angles.yaw[7]", lower: 54.71 deg, upper: 94.71 deg, scale: 1 deg}
  - {name: yaw_08, key: "phases[10].guidance.euler_angles.yaw[8]", lower: 55.54 deg, upper: 95.54 deg, scale: 1 deg}
  - {name: yaw_09, key: "phases[10].guidance.euler_angles.yaw[9]", lower: 56.41 deg, upper: 96.41 deg, scale: 1 deg}
  - {name: yaw_10, key: "phases[10].guidance.euler_angles.yaw[10]", lower: 57.3 deg, upper: 97.3 deg, scale: 1 deg}
  - {name: yaw_11, key: "phases[10].guidance.euler_angles.yaw[11]", lower: 58.24 deg, upper: 98.24 deg, scale: 1 deg}
  - {name: yaw_12, key: "phases[10].guidance.euler_angles.yaw[12]", lower: 59.2 deg, upper: 99.2 deg, scale: 1 deg}
  - {name: yaw_13, key: "phases[10].guidance.euler_angles.yaw[13]", lower: 60.21 deg, upper: 100.21 deg, scale: 1 deg}
  - {name: yaw_14, key: "phases[10].guidance.euler_angles.yaw[14]", lower: 61.25 deg, upper: 101.25 deg, scale: 1 deg}
  - {name: yaw_15, key: "phases[10].guidance.euler_angles.yaw[15]", lower: 62.34 deg, upper: 102.34 deg, scale: 1 deg}
  - {name: yaw_16, key: "phases[10].guidance.euler_angles.yaw[16]", lower: 63.47 deg, upper: 103.47 deg, scale: 1 deg}
  - {name: pitch_00, key: "phases[10].guidance.euler_angles.pitch[0]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_01, key: "phases[10].guidance.euler_angles.pitch[1]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_02, key: "phases[10].guidance.euler_angles.pitch[2]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_03, key: "phases[10].guidance.euler_angles.pitch[3]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_04, key: "phases[10].guidance.euler_angles.pitch[4]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_05, key: "phases[10].guidance.euler_angles.pitch[5]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_06, key: "phases[10].guidance.euler_angles.pitch[6]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_07, key: "phases[10].guidance.euler_angles.pitch[7]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_08, key: "phases[10].guidance.euler_angles.pitch[8]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_09, key: "phases[10].guidance.euler_angles.pitch[9]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_10, key: "phases[10].guidance.euler_angles.pitch[10]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_11, key: "phases[10].guidance.euler_angles.pitch[11]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_12, key: "phases[10].guidance.euler_angles.pitch[12]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_13, key: "phases[10].guidance.euler_angles.pitch[13]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_14, key: "phases[10].guidance.euler_angles.pitch[14]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_15, key: "phases[10].guidance.euler_angles.pitch[15]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: pitch_16, key: "phases[10].guidance.euler_angles.pitch[16]", lower: -30 deg, upper: 40 deg, scale: 1 deg}
  - {name: burn1_duration, key: "phases[10].end.time_in_phase", lower: 380 s, upper: 440 s, scale: 10 s}

objective: {maximise: propellant, at: end, scale: 10 kg}

constraints:
  - {name: semi_major_axis, variable: orbit_a, at: end, equals: 6978.137 km, tolerance: 0.5 km,
     scale: 10 km}
  - {name: eccentricity, variable: orbit_e, at: end, max: 5e-4, tolerance: 1e-5, scale: 1e-3}
  - {name: inclination, variable: orbit_i, at: end, equals: 35 deg, tolerance: 0.01 deg,
     scale: 1 deg}
  - {name: raan, variable: orbit_raan, at: end, equals: 240 deg, tolerance: 0.05 deg,
     scale: 1 deg}

solver:
  method: "nlopt:LD_SLSQP"
  differences: forward
  x_tol: 1e-8
  max_runs: 20000
