# A small two-stage solid vehicle with a fairing, the base of every case in tests/corpus.
vehicle:
  stages:
    - name: stage1
      dry: {mass: 400 kg, cg: {x: 2 m}, inertia: {xx: 50 kg*m^2, yy: 900 kg*m^2, zz: 900 kg*m^2}}
      propellant: {mass: 1600 kg, cg: {x: 2.2 m}, inertia: {xx: 150 kg*m^2, yy: 2500 kg*m^2, zz: 2500 kg*m^2}}
      motors:
        - name: motor1
          type: solid
          thrust_curve: {file: thrust1.csv}
    - name: stage2
      dry: {mass: 100 kg, cg: {x: 5 m}, inertia: {xx: 10 kg*m^2, yy: 80 kg*m^2, zz: 80 kg*m^2}}
      propellant: {mass: 400 kg, cg: {x: 5.2 m}, inertia: {xx: 30 kg*m^2, yy: 200 kg*m^2, zz: 200 kg*m^2}}
      motors:
        - name: motor2
          type: liquid
          vacuum_thrust: 15 kN
          vacuum_isp: 300 s
  items:
    - {name: fairing, mass: 50 kg, cg: {x: 6.5 m}}
  aerodynamics:
    - {name: body, type: body_axis, reference_area: 0.5 m^2, span: 0.8 m, chord: 0.8 m, drag: 0.3}
