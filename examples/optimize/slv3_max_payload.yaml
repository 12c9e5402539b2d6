name: SLV-3-class maximum payload to a 400 km circular orbit under a dynamic-pressure limit
description: >
  Level 2 of the optimisation hierarchy (paper §3.2) on the 3-DOF simulator: the payload mass,
  the pitch-kick angle and the pitch rates of stages 2 and 3 of examples/slv3/mission.yaml are
  chosen to carry the largest payload into a 400 km circular orbit (semi-major axis 400 km
  above the equatorial radius, eccentricity at most 3e-4, i.e. perigee and apogee within about
  2 km of 400 km) while the dynamic pressure stays below 100 kPa (the nominal mission peaks at
  105 kPa). The coast still ends at apogee, where the spin-stabilised fourth stage fires
  horizontally, so the pitch programme sets the apogee altitude and the payload the fourth
  stage's velocity increment. The result, out/slv3_max_payload/mission.yaml, is the SLV-3
  mission with these four keys changed; `simspace run` flies it in 6-DOF.

mission: slv3_400km_mission.yaml

runs:
  dof: 3
  set:
    # Fixed steps: the finite-difference gradients need runs that vary smoothly with the
    # design values. An adaptive method changes its step sequence with them, which shows as
    # noise (dopri5 at 1e-10: ~3e-8 relative in the semi-major axis, ~3e-6 in the dense-output
    # samples of the dynamic pressure); rk4 at 0.5 s is smooth to round-off and within
    # ~1 km of the 0.01 s reference in apogee (0.04 km in perigee).
    simulation.integrator: {method: rk4, step: 0.5 s}
    simulation.event_tolerance: 1e-9 s
    # The 280 s coast to apogee is gravity alone: 5 s steps fly it as well as 0.5 s do (the
    # optimum moves by < 1e-4 kg) in a tenth of the steps; it was half of every run.
    phases[8].integrator: {step: 5 s}

design_variables:
  - {name: payload, key: "vehicle.items[0].mass", lower: 10 kg, upper: 150 kg, scale: 10 kg}
  - {name: kick_angle, key: "phases[1].guidance.pitch_kick.angle", lower: 5 deg, upper: 21 deg,
     scale: 1 deg}
  - {name: stage2_pitch_rate, key: "phases[5].guidance.pitch_rate.rate", lower: -5 deg/s,
     upper: 0 deg/s, scale: 0.1 deg/s}
  - {name: stage3_pitch_rate, key: "phases[7].guidance.pitch_rate.rate", lower: -3 deg/s,
     upper: 1 deg/s, scale: 0.1 deg/s}
  - {name: coast_yaw, key: "phases[8].guidance.hold_attitude.yaw", lower: 120 deg,
     upper: 150 deg, scale: 1 deg}
  - {name: coast_pitch, key: "phases[8].guidance.hold_attitude.pitch", lower: -30 deg,
     upper: 10 deg, scale: 1 deg}

objective: {maximise: payload}

constraints:
  - {name: semi_major_axis, variable: orbit_a, at: end, equals: 6778.137 km,
     tolerance: 0.2 km, scale: 10 km}
  - {name: eccentricity, variable: orbit_e, at: end, max: 3e-4, tolerance: 1e-5, scale: 1e-3}
  - {name: max_q, variable: qbar, max: 100 kPa, tolerance: 0.2 kPa, scale: 10 kPa}

# NLopt's SLSQP: 34.18 kg in 423 runs. `method: multipliers` (eq. 60 with the BFGS
# inner minimiser) reaches the same optimum, 34.190 kg, in 4,178 runs and 15 outer iterations
# (tests/validation/optimize_test.cpp runs both).
solver:
  method: "nlopt:LD_SLSQP"
  # Gradients by differences of runs (the default). `derivatives: sensitivities` takes them
  # from one run per point instead (docs/optimization.md, "Derivatives of a flight from one
  # run"): 34.17976 kg in 56 runs + 56 sensitivity runs, slower today (2.0 s against 0.33 s).
  # `simspace optimize ... --set solver.derivatives=sensitivities` tries it without editing.
  derivatives: finite_differences
  minimiser: bfgs
  max_outer: 40
  differences: forward
  difference_step: 1e-7
  gradient_tol: 1e-6
  x_tol: 1e-8
  multiplier_tol: 1e-3
