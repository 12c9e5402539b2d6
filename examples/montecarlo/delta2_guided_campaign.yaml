# A Monte Carlo campaign of the Delta II 7920-class mission with its second stage flown by the
# explicit guidance (examples/delta2/mission_guided.yaml), in 3-DOF:
#   simspace montecarlo examples/montecarlo/delta2_guided_campaign.yaml -o out/delta2_mc
# The guidance flies every dispersed vehicle to its 600 km circular orbit: the orbit scatter
# measures the guidance, the propellant left measures the margin the dispersions eat.
# The magnitudes are illustrative engineering values, not Delta II data.
name: Delta II guided second stage, dispersions
mission: ../delta2/mission_guided.yaml
samples: 200
seed: 19890214
runs:
  dof: 3
  set:
    # Thrust scales of the core, the second stage and the two groups of boosters (dispersed).
    vehicle.stages[core].motors[rs27a].thrust_scale: 1
    vehicle.stages[stage2].motors[aj10].thrust_scale: 1

dispersions:
  - {name: core_thrust_scale, key: "vehicle.stages[core].motors[rs27a].thrust_scale",
     normal: {sd: 0.01}}
  - {name: aj10_thrust_scale, key: "vehicle.stages[stage2].motors[aj10].thrust_scale",
     normal: {sd: 0.01}}
  - {name: payload_mass, key: "vehicle.items[0].mass", normal: {sd: 20 kg}}
  - {name: azimuth, key: launch.azimuth, normal: {sd: 0.2 deg}}
  - {name: kick_angle, key: "phases[pitch_over].guidance.pitch_kick.angle", normal: {sd: 0.3 deg}}

outputs:
  - {name: perigee, column: perigee_altitude, at_least: 598 km}
  - {name: apogee, column: apogee_altitude, at_most: 602 km}
  - {name: inclination, column: orbit_i}
  - {name: propellant_left, column: propellant}
  - {name: max_qbar, column: qbar, path: max}

ellipses:
  - {name: orbit, x: perigee, y: apogee}
