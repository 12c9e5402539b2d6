staging:
  objective: min_liftoff_mass
  payload: 100 kg
  ideal_velocity: 6 km/s
  stages:
    - {exhaust_speed: 2500 m/s, structural_ratio: 0.1}
    - {exhaust_speed: 3000 m/s, structural_ratio: 0.12}
