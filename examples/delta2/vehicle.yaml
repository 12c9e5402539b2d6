# Delta II 7920-class vehicle: liquid core (RS-27A), nine GEM-40 strap-on solid boosters (six
# lit on the ground, three in the air), a restartable storable-propellant second stage
# (AJ10-118K), a 10 ft composite fairing. Public figures, rounded (README.md next to this file
# lists them and their sources); everything else (dry-mass split, stations, inertias, thrust
# shapes, aerodynamics) is ESTIMATED, chosen to be consistent with them.
#
# Body axes: x forward from the base of the core (its engine exit plane), y right, z down.
# Stations: boosters 0-11 m around the core at 1.73 m from its axis, every 40 deg (air-lit at
# 0, 120, 240 deg; ground-lit group A at 40, 160, 280 deg, group B at 80, 200, 320 deg, each
# group symmetric so that it adds no moment); core 0-26 m; second stage 26-32 m; payload
# 32-34 m; fairing 30-38.5 m.
#
# GEM-40 thrust: vacuum curves, one shape for all nine, scaled so that the vacuum impulse is
# propellant x Isp x g0 (ground-lit 274 s: 31.613 MN s, mean 499.4 kN over
# 63.3 s; air-lit, extended nozzle, 283 s: 32.651 MN s). The sea-level thrust of a
# ground-lit motor is the vacuum curve less 101325 Pa x 0.52 m^2 = 52.7 kN (446 kN mean).

# One thrust curve per kind, written at its first booster (YAML anchor) and aliased after.

# Debris drag (`debris:`, docs/vehicle.md and docs/range-safety.md), ESTIMATED, not Delta II
# data: a spent stage tumbles, so its reference area is its mean projected area over all
# orientations, a quarter of its surface area (Cauchy's formula for a convex body): a GEM-40
# (1.02 m x 11 m) 9.2 m^2, the core (2.44 m x 26 m) 52 m^2; the fairing's half-shells (~68 m^2
# of shell) are plates, half their area, 34 m^2. The tumbling-cylinder C_D(M) is an engineering
# shape (0.75 subsonic, a transonic rise to ~1.1, ~1 hypersonic); the shells take 1.2.
vehicle:
  stages:
    - name: gem_air_1
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: 1.73 m, z: 0.0 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: 1.73 m, z: 0.0 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_air_1_motor
          type: solid
          thrust_curve: &air_lit
            time:   {values: [0, 0.3, 5, 20, 35, 50, 58, 61, 63.3], unit: s}
            thrust: {values: [487.59, 574.28, 595.95, 574.28, 541.77, 503.85, 406.33, 189.62, 0.0], unit: kN}
          nozzle_exit_area: 0.75 m^2
          thrust_point: {x: 0 m, y: 1.73 m, z: 0.0 m}
    - name: gem_air_2
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: -0.865 m, z: 1.498 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: -0.865 m, z: 1.498 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_air_2_motor
          type: solid
          thrust_curve: *air_lit
          nozzle_exit_area: 0.75 m^2
          thrust_point: {x: 0 m, y: -0.865 m, z: 1.498 m}
    - name: gem_air_3
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: -0.865 m, z: -1.498 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: -0.865 m, z: -1.498 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_air_3_motor
          type: solid
          thrust_curve: *air_lit
          nozzle_exit_area: 0.75 m^2
          thrust_point: {x: 0 m, y: -0.865 m, z: -1.498 m}
    - name: gem_a1
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: 1.325 m, z: 1.112 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: 1.325 m, z: 1.112 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_a1_motor
          type: solid
          thrust_curve: &ground_lit
            time:   {values: [0, 0.3, 5, 20, 35, 50, 58, 61, 63.3], unit: s}
            thrust: {values: [472.09, 556.01, 577.0, 556.01, 524.54, 487.82, 393.41, 183.59, 0.0], unit: kN}
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: 1.325 m, z: 1.112 m}
    - name: gem_a2
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: -1.626 m, z: 0.592 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: -1.626 m, z: 0.592 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_a2_motor
          type: solid
          thrust_curve: *ground_lit
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: -1.626 m, z: 0.592 m}
    - name: gem_a3
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: 0.3 m, z: -1.704 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: 0.3 m, z: -1.704 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_a3_motor
          type: solid
          thrust_curve: *ground_lit
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: 0.3 m, z: -1.704 m}
    - name: gem_b1
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: 0.3 m, z: 1.704 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: 0.3 m, z: 1.704 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_b1_motor
          type: solid
          thrust_curve: *ground_lit
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: 0.3 m, z: 1.704 m}
    - name: gem_b2
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: -1.626 m, z: -0.592 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: -1.626 m, z: -0.592 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_b2_motor
          type: solid
          thrust_curve: *ground_lit
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: -1.626 m, z: -0.592 m}
    - name: gem_b3
      debris: {reference_area: 9.2 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1315 kg, cg: {x: 5.8 m, y: 1.325 m, z: -1.112 m},
             inertia: {xx: 342.0 kg*m^2, yy: 13431 kg*m^2, zz: 13431 kg*m^2}}
      propellant: {mass: 11765 kg, cg: {x: 5.3 m, y: 1.325 m, z: -1.112 m},
             inertia: {xx: 1706 kg*m^2, yy: 98895 kg*m^2, zz: 98895 kg*m^2}}
      motors:
        - name: gem_b3_motor
          type: solid
          thrust_curve: *ground_lit
          nozzle_exit_area: 0.52 m^2
          thrust_point: {x: 0 m, y: 1.325 m, z: -1.112 m}
    # Core (Thor XLT-C first stage, "Extra Long Tank"): 96.1 t of LOX/RP-1, one RS-27A with its
    # verniers, 26 m long, 2.44 m diameter.
    - name: core
      debris: {reference_area: 52 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 5680 kg, cg: {x: 10.5 m},           # tank structure, engine, interstage
             inertia: {xx: 8454 kg*m^2, yy: 324200 kg*m^2, zz: 324200 kg*m^2}}  # shell L 26 m, r 1.22 m
      propellant: {mass: 96120 kg, cg: {x: 12.5 m},    # LOX over RP-1, 3-24 m
             inertia: {xx: 69200 kg*m^2, yy: 3.92e6 kg*m^2, zz: 3.92e6 kg*m^2}}  # cylinder L 21 m, r 1.2 m
      motors:
        - name: rs27a
          type: liquid
          vacuum_thrust: 1054.2 kN
          vacuum_isp: 302 s
          sea_level_thrust: 890 kN
          thrust_point: {x: 0 m}
    # Second stage (Delta K): 6.0 t of N2O4/Aerozine-50, one restartable AJ10-118K, with the
    # guidance section; 6 m long, 2.44 m diameter.
    - name: stage2
      dry:  {mass: 950 kg, cg: {x: 28.0 m},
             inertia: {xx: 1414 kg*m^2, yy: 3560 kg*m^2, zz: 3560 kg*m^2}}
      propellant: {mass: 6004 kg, cg: {x: 29.0 m},
             inertia: {xx: 3900 kg*m^2, yy: 6000 kg*m^2, zz: 6000 kg*m^2}}
      motors:
        - name: aj10
          type: liquid
          vacuum_thrust: 43.657 kN
          vacuum_isp: 319.2 s
          nozzle_exit_area: 0.6 m^2                     # estimated; lit above 100 km only
          thrust_point: {x: 26.0 m}
  items:
    # The spacecraft: its mass is what the optimisation problems choose.
    - {name: payload, mass: 2000 kg, cg: {x: 33.0 m},
       inertia: {xx: 1000 kg*m^2, yy: 1500 kg*m^2, zz: 1500 kg*m^2}}
    # 10 ft composite fairing: thin shell, r 1.5 m, L 8.5 m.
    - {name: fairing, mass: 840 kg, cg: {x: 34.0 m},
       inertia: {xx: 1890 kg*m^2, yy: 6000 kg*m^2, zz: 6000 kg*m^2},
       debris: {reference_area: 34 m^2, drag_coefficient: 1.2}}

  # Aerodynamics (the paper's rocket model; reference: the 2.44 m core, 4.676 m^2). ESTIMATED:
  # the axial-force shape of a blunt-nosed launcher (subsonic ~0.35, transonic peak near
  # Mach 1.1, falling to ~0.3 at Mach 5), raised by 60 % while the boosters are on (their
  # frontal area is 9 x 0.82 m^2 against the core's 4.68 m^2, with nose cones), normal force
  # of nose and body; the vehicle is aerodynamically unstable (cp ahead of the cg), as
  # launchers are, and is held by its control.
  aerodynamics:
    - name: with_boosters
      type: rocket
      reference_area: 4.676 m^2
      reference_diameter: 2.44 m
      axial_force:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.6, 0.9, 1.1, 1.3, 1.6, 2, 3, 5, 10]}]
          values: [0.56, 0.56, 0.70, 1.04, 1.00, 0.90, 0.80, 0.64, 0.50, 0.45]
          extrapolation: clamp
      normal_force_slope: 4.0 rad^-1
      cp_station: 24.0 m
      c5: -400
      c7: -400
    - name: core_only
      type: rocket
      reference_area: 4.676 m^2
      reference_diameter: 2.44 m
      axial_force:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.6, 0.9, 1.1, 1.3, 1.6, 2, 3, 5, 10]}]
          values: [0.35, 0.35, 0.44, 0.65, 0.62, 0.56, 0.50, 0.40, 0.31, 0.28]
          extrapolation: clamp
      normal_force_slope: 3.0 rad^-1
      cp_station: 27.0 m
      c5: -300
      c7: -300
