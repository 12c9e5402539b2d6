# SLV-3-class vehicle: the Indian SLV-3 (ISRO, flights 1979-1983), four solid stages, ~17 t at
# lift-off, ~22 m long, 1 m core diameter, ~40 kg to low earth orbit. Sources and the
# derivation of every number are in README.md next to this file; in short:
#   [S1] ISRO via indiandefensenews.in (2018-08) and news.abplive.com (2022-08): all solid, four
#        stages, 22 m, 17 t, 40 kg class to LEO, open-loop guidance with a stored pitch programme.
#   [S2] Hindustan Times archive (18 Jul 1980 launch): 17 t at lift-off of which 13 t propellant,
#        22 m, RS-1 35 kg in orbit eight minutes after lift-off, fourth stage gave almost half of
#        the 28,000 km/h orbital speed.
#   [S3] satellitenewsnetwork.com (SLV-3 E1 article, citing Space India): lift-off thrust
#        454.93 kN, total mass 17,610 kg, core diameter 1.0 m, 40 kg to a 400 km orbit.
#   [S4] Wikipedia infobox of the ASLV (db0nus869y26v.cloudfront.net mirror), whose boosters and
#        stages 2-5 are SLV-3 motors: boosters (= SLV-3 stage 1) 502.6 kN, 253 s, 49 s; stage 3
#        (= SLV-3 stage 2) 304 kN, 276 s, 36 s; stage 4 (= SLV-3 stage 3) 90.7 kN, 277 s, 45 s;
#        stage 5 (= SLV-3 stage 4) 35 kN, 281 s, 33 s.
#   [S5] thephilatelist.in (1981 stamp notes): 22.6 m, 17 t; secondary-injection thrust vector
#        control, bipropellant and monopropellant reaction control; the fourth stage and the
#        satellite interface spin-stabilised under a heat shield.
#   [S6] raumfahrtkalender.de (SLV-3 page): stage 1 segmented steel (15CDV6) case with movable
#        aerodynamic surfaces (fins) and TVC, stages 3 and 4 fibre-reinforced-plastic cases,
#        spin-stabilised fourth stage, two-half-shell glass-phenolic heat shield.
# ESTIMATED (not found in the sources): every dry mass, the heat-shield mass, all stations and
# inertias, the propellant split of stages 2-4, the thrust-time shapes, the nozzle exit area and
# all aerodynamic coefficients. They are chosen to be consistent with the sourced totals.
#
# Body axes: x forward along the axis from the body origin at the base of the vehicle (the
# stage-1 nozzle exit plane), so every station below is "metres forward of the base"; y right,
# z down. Stations: stage 1 0-10.0 m, stage 2 10.0-16.2 m, stage 3 16.2-19.0 m, stage 4 motor
# 19.0-20.6 m, payload 20.6-21.3 m, heat shield 18.9-22.0 m (nose tip at 22.0 m).
# Inertias (estimates): dry structures as thin cylindrical shells, Ixx = m r^2,
# Iyy = m (r^2/2 + L^2/12); propellant grains as hollow cylinders, Ixx = m (ro^2 + ri^2)/2,
# Iyy = m ((ro^2 + ri^2)/4 + L^2/12).
# Thrust curves are vacuum curves (design_pressure 0), a few points each, scaled so that their
# integral is propellant mass x vacuum Isp x g0 (the motor model derives the mass flow from
# the curve, so the mean vacuum Isp of each motor is exactly the [S4] value).

# Debris drag (`debris:`, docs/vehicle.md and docs/range-safety.md), ESTIMATED, not SLV-3
# data: a spent stage tumbles, so its reference area is its mean projected area over all
# orientations, a quarter of its surface area (Cauchy's formula for a convex body): stage 1
# (1 m x 10 m) 8.25 m^2, stage 2 (1 m x 6.2 m) 5.26 m^2, stage 3 (0.9 m x 2.8 m) 2.30 m^2;
# the heat shield's two half-shells (~6 m^2 of shell) are plates, half their area, 3 m^2. The
# tumbling-cylinder C_D(M) is an engineering shape (0.75 subsonic, a transonic rise to ~1.1,
# ~1 hypersonic); the shells take a constant 1.2.
vehicle:
  stages:
    - name: stage1
      debris: {reference_area: 8.25 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      # 8.6 t of propellant: 253 s [S4] x 8.6 t x g0 / 49 s = 435 kN mean, in line with the
      # 455 kN lift-off thrust [S3]; 13 t total [S2] less 8.6 t leaves 4.4 t for stages 2-4.
      dry:  {mass: 2390 kg, cg: {x: 4.3 m},             # steel case, nozzle, SITVC, fins, skirt
             inertia: {xx: 597.5 kg*m^2, yy: 20215 kg*m^2, zz: 20215 kg*m^2}}     # L 10 m, r 0.5 m
      propellant: {mass: 8600 kg, cg: {x: 4.8 m},       # grain 1.2-8.4 m, ro 0.49 m, ri 0.15 m
             inertia: {xx: 1129 kg*m^2, yy: 37717 kg*m^2, zz: 37717 kg*m^2}}
      motors:
        - name: stage1_motor
          type: solid
          # Peak 507 kN vacuum (502.6 kN [S4]); 49 s burn [S4]; at sea level the exit-area term
          # (101325 Pa x 0.47 m^2 = 47.6 kN) leaves 454.5 kN at lift-off (454.93 kN [S3]).
          thrust_curve:
            time:   {values: [0, 0.4, 3, 15, 30, 42, 46, 49], unit: s}
            thrust: {values: [502.1, 507.2, 507.2, 486.9, 456.5, 415.9, 202.9, 0], unit: kN}
          design_pressure: 0 Pa
          nozzle_exit_area: 0.47 m^2                     # estimated, exit diameter 0.77 m
          thrust_point: {x: 0 m}
    - name: stage2
      debris: {reference_area: 5.26 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 1000 kg, cg: {x: 12.6 m},            # steel case, interstage, RCS
             inertia: {xx: 250 kg*m^2, yy: 3328 kg*m^2, zz: 3328 kg*m^2}}          # L 6.2 m, r 0.5 m
      propellant: {mass: 3150 kg, cg: {x: 13.3 m},      # grain L 3.6 m, ro 0.49 m, ri 0.12 m
             inertia: {xx: 401 kg*m^2, yy: 3602 kg*m^2, zz: 3602 kg*m^2}}
      motors:
        - name: stage2_motor
          type: solid
          # 276 s [S4]; 40 s burn (the 36 s of [S4] is the ASLV flight value; the brief's ~40 s
          # is kept): 8.53 MN s, mean 213 kN, peak 256 kN (304 kN max in [S4]).
          thrust_curve:
            time:   {values: [0, 0.4, 10, 25, 34, 38, 40], unit: s}
            thrust: {values: [230.4, 256.0, 243.2, 220.2, 199.7, 89.6, 0], unit: kN}
          nozzle_exit_area: 0.2 m^2                      # estimated; ignites above 40 km
          thrust_point: {x: 10.3 m}
    - name: stage3
      debris: {reference_area: 2.30 m^2, drag: {mach: [0, 0.6, 1.0, 1.5, 3, 10], cd: [0.75, 0.8, 1.05, 1.1, 1.0, 0.95]}}
      dry:  {mass: 300 kg, cg: {x: 17.3 m},             # FRP case [S6], interstage, RCS
             inertia: {xx: 60.8 kg*m^2, yy: 226.4 kg*m^2, zz: 226.4 kg*m^2}}       # L 2.8 m, r 0.45 m
      propellant: {mass: 1080 kg, cg: {x: 17.7 m},      # grain L 1.9 m, ro 0.42 m, ri 0.1 m
             inertia: {xx: 100.7 kg*m^2, yy: 375.2 kg*m^2, zz: 375.2 kg*m^2}}
      motors:
        - name: stage3_motor
          type: solid
          # 277 s, 45 s burn [S4]: 2.93 MN s, mean 65 kN, peak 83 kN (90.7 kN max in [S4]).
          thrust_curve:
            time:   {values: [0, 0.5, 10, 25, 38, 42, 45], unit: s}
            thrust: {values: [74.5, 82.8, 77.0, 67.9, 59.6, 29.0, 0], unit: kN}
          thrust_point: {x: 16.4 m}
    - name: stage4
      dry:  {mass: 80 kg, cg: {x: 19.7 m},              # FRP case [S6], spin table, interface
             inertia: {xx: 9.8 kg*m^2, yy: 22.0 kg*m^2, zz: 22.0 kg*m^2}}          # L 1.6 m, r 0.35 m
      propellant: {mass: 262 kg, cg: {x: 19.9 m},       # grain L 1.0 m, ro 0.32 m, ri 0.06 m
             inertia: {xx: 13.9 kg*m^2, yy: 28.8 kg*m^2, zz: 28.8 kg*m^2}}
      motors:
        - name: stage4_motor
          type: solid
          # 281 s, 33 s burn [S4]: 722 kN s, mean 21.9 kN, peak 26.7 kN (35 kN max in [S4]).
          # Ideal stage delta-v 2756 m/s x ln(382/120) = 3.19 km/s, "almost half" the orbital
          # speed [S2].
          thrust_curve:
            time:   {values: [0, 0.4, 8, 20, 28, 31, 33], unit: s}
            thrust: {values: [24.0, 26.7, 25.3, 22.9, 20.0, 9.3, 0], unit: kN}
          thrust_point: {x: 19.1 m}
  items:
    # Rohini RS-1 was 35 kg, RS-D1 38 kg [S1, S2]; the 40 kg class payload of [S1, S3].
    - {name: rohini, mass: 40 kg, cg: {x: 20.9 m},
       inertia: {xx: 1.8 kg*m^2, yy: 2.5 kg*m^2, zz: 2.5 kg*m^2}}
    # Heat shield (payload fairing) [S5, S6]: mass estimated; ogive 18.9-22.0 m.
    - {name: heat_shield, mass: 120 kg, cg: {x: 20.6 m},
       inertia: {xx: 24.3 kg*m^2, yy: 108.2 kg*m^2, zz: 108.2 kg*m^2},
       debris: {reference_area: 3 m^2, drag_coefficient: 1.2}}
  # Lift-off mass 17,022 kg (17 t [S1, S2]; 17,610 kg in [S3]), lift-off cg 8.25 m.

  # Aerodynamics: the paper's rocket model (axial force, normal-force slope, centre of pressure;
  # docs/vehicle.md), reference area of the 1 m core (0.7854 m^2), reference diameter 1 m.
  # ESTIMATED, not SLV-3 data: C_A(M) is the usual shape for a slender finned rocket with a
  # blunt ogive nose (subsonic 0.30, transonic peak 0.64 near M 1.1-1.2, falling to ~0.25 at
  # high Mach); C_N_alpha and x_cp are Barrowman-type sums of the nose (2 /rad at ~1.2 m aft of
  # the tip, x = 20.8 m) and four fins at the base (semi-span 0.8 m, root chord 1.5 m, tip chord
  # 0.6 m: 6.1 /rad subsonic with body interference, centre at x = 0.9 m), with the fins'
  # supersonic slope falling as ~4/sqrt(M^2 - 1). Lift-off static margin (8.25 - 5.9) / 1 m =
  # 2.3 calibres. Damping C5 = C7 = -600 (fins 7.4 calibres aft of the cg: -2 C_N_fins l^2).
  aerodynamics:
    - name: slv3_full                              # stages 1-4 with fins and heat shield
      type: rocket
      reference_area: 0.7854 m^2
      reference_diameter: 1 m
      axial_force:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.5, 0.8, 0.95, 1.05, 1.2, 1.5, 2, 3, 4, 6, 10]}]
          values: [0.30, 0.30, 0.32, 0.45, 0.62, 0.64, 0.58, 0.50, 0.40, 0.34, 0.28, 0.24]
          extrapolation: clamp
      normal_force_slope:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.8, 1.0, 1.2, 1.5, 2, 3, 4, 6, 10]}]
          values: [8.0, 8.3, 8.8, 8.6, 7.6, 6.6, 5.4, 4.6, 3.8, 3.4]
          unit: rad^-1
          extrapolation: clamp
      cp_station:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.8, 1.0, 1.2, 1.5, 2, 3, 4, 6, 10]}]
          values: [5.9, 5.9, 5.6, 5.7, 6.1, 6.9, 8.3, 9.6, 11.4, 12.6]
          unit: m
          extrapolation: clamp
      c5: -600                                     # pitch damping, per q D / (2V)
      c7: -600                                     # yaw damping, per r D / (2V)
    - name: slv3_upper                             # stages 2-4 with heat shield, no fins
      type: rocket
      reference_area: 0.7854 m^2
      reference_diameter: 1 m
      axial_force:
        table:
          axes: [{variable: mach, breakpoints: [0, 0.9, 1.1, 1.5, 2, 4, 10]}]
          values: [0.25, 0.30, 0.48, 0.45, 0.40, 0.28, 0.20]
          extrapolation: clamp
      normal_force_slope: 2.5 rad^-1               # nose and body; unstable (cp ahead of cg)
      cp_station: 19.0 m
      c5: -20
      c7: -20
