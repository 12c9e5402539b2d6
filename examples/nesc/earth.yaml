# The earth, atmosphere and run settings shared by the NESC atmospheric check-cases
# (NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
# Simulations", E. B. Jackson et al., 2015; scenario definitions transcribed from
# shared/validation/PROVENANCE.md).

environment:
  earth: {ellipsoid: {a: 6378137 m, inverse_f: 298.257223563}}   # WGS-84
  rotation_rate: 7.292115e-5 rad/s
  gravity: {zonal: {mu: 3.986004418e14 m^3/s^2, radius: 6378137 m, j2: 1.08262982e-3}}
  atmosphere: us76
  wind: none

simulation:
  dof: 6
  # dopri5 at 1e-12 (dense output on the 1 s grid): the NESC comparison as rk4 at 0.01 s to four
  # digits of every worst ratio to the tools' spread, with 3x (tumbling brick) to 200x fewer
  # evaluations (docs/performance.md)
  integrator: {method: dopri5, step: 0.1 s, abs_tol: 1e-12, rel_tol: 1e-12}
  output: {interval: 1 s}
  max_time: 30 s
  event_tolerance: 1e-9 s
  stop_at_ground_impact: true
