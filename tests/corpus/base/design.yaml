# Requirements of a two-stage liquid launcher (simspace design, docs/design.md).
name: corpus design
objective: min_liftoff_mass
payload: 500 kg
target: {perigee_altitude: 200 km, apogee_altitude: 200 km, inclination: 30 deg}
stages:
  - {propulsion: liquid, isp_vacuum: 300 s, isp_sea_level: 270 s, thrust_to_weight: 1.6,
     structural_ratio: 0.08, diameter: 2 m}
  - {propulsion: liquid, isp_vacuum: 340 s, thrust_to_weight: 0.9, structural_ratio: 0.1,
     diameter: 2 m}
mission: design_mission.yaml
trajectory:
  - {name: kick, key: "phases[1].guidance.pitch_kick.angle", lower: 3 deg, upper: 9 deg, scale: 0.1 deg}
  - {name: azimuth, key: launch.azimuth, lower: 80 deg, upper: 100 deg, scale: 1 deg}
limits: {propellant_reserve: 100 kg}
level3:
  - {dof: 3}
cycles: {max: 1}
