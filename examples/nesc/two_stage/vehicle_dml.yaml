# NESC check-case 17's two-stage rocket read directly from the DAVE-ML package
# shared/validation/nesc/models/two-stage_package/ (docs/dave-ml.md): the same vehicle as
# vehicle.yaml, whose comments explain the body axes (origin at the lift-off cg, 16.91879 m aft
# of the nose) and the two aerodynamic configurations.
#
# twostage_inertia.dml gives the whole vehicle. Before staging (stagedFlag 0) it is the stack
# stage 1 + stage 2 (full) with its moment reference centre at the body origin; stage 1's own
# mass properties are that stack less stage 2 (stack: true), sampled every 1000 kg of stage-1
# propellant with lagrange3 (as stage1_mass_table.csv). After staging (stagedFlag 1) it is
# stage 2 alone, with its moment reference centre 4.79798 m aft of the nose (x = 12.12081 m).

vehicle:
  stages:
    - name: stage1
      dave_ml:
        file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_inertia.dml
        inputs: {stagedFlag: 0, stg1fuelUsed: consumed, stg2fuelUsed: 0}
        outputs: &inertia {mass: XMASS, cg_x: DXCG, cg_y: DYCG, cg_z: DZCG,
                           ixx: XIXX, iyy: XIYY, izz: XIZZ, ixy: XIXY, ixz: XIZX, iyz: XIYZ}
        reference_point: {x: 0 m}
        stack: true
        propellant: 180000 kg
        step: 1000 kg
        method: lagrange3
      motors:
        - name: stage1_engine
          type: liquid
          dave_ml:
            file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_prop.dml
            inputs: {stg1firing: 1, stg2firing: 0}
            outputs: {thrust: thrust, mass_flow: mdot}
          thrust_point: {x: -18.08121 m}
    - name: stage2
      dave_ml:
        file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_inertia.dml
        inputs: {stagedFlag: 1, stg1fuelUsed: 0, stg2fuelUsed: consumed}
        outputs: *inertia
        reference_point: {x: 12.12081 m}
        propellant: 80000 kg
        method: linear
      motors:
        - name: stage2_engine
          type: liquid
          dave_ml:
            file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_prop.dml
            inputs: {stg1firing: 0, stg2firing: 1}
            outputs: {thrust: thrust, mass_flow: mdot}
          thrust_point: {x: 6.91879 m}

  aerodynamics:
    - name: two_stage_full
      dave_ml:
        file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_aero.dml
        inputs: {alpha: alpha, beta: beta}
        outputs: &aero {lift: totalCoefficientOfLift, drag: totalCoefficientOfDrag,
                        side_force: aeroBodyForceCoefficient_Y,
                        roll: aeroBodyMomentCoefficient_Roll,
                        pitch: aeroBodyMomentCoefficient_Pitch,
                        yaw: aeroBodyMomentCoefficient_Yaw,
                        reference_area: sref, span: bspan, chord: cbar}
        moment_reference: {x: 0 m}
    - name: two_stage_upper
      dave_ml:
        file: ../../../../shared/validation/nesc/models/two-stage_package/twostage_aero.dml
        inputs: {alpha: alpha, beta: beta}
        outputs: *aero
        moment_reference: {x: 12.12081 m}
