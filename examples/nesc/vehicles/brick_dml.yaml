# The NESC tumbling brick read directly from its DAVE-ML models (docs/dave-ml.md): the same
# vehicle as brick.yaml. The models are the NESC originals in the shared validation folder
# (shared/validation/nesc/models/, beside this source tree), read where they are.

vehicle:
  stages:
    - name: brick
      dave_ml:
        file: ../../../../shared/validation/nesc/models/brick_inertia.dml
        outputs: {mass: XMASS, cg_x: DXCG, cg_y: DYCG, cg_z: DZCG,
                  ixx: XIXX, iyy: XIYY, izz: XIZZ, ixy: XIXY, ixz: XIZX, iyz: XIYZ}
  aerodynamics:
    - name: brick_damping
      dave_ml:
        file: ../../../../shared/validation/nesc/models/brick_aero.dml
        inputs: {VRW: airspeed, PB: p, QB: q, RB: r}
        # Drag 0 instead of the model's CD: the check-cases fly the brick without drag (see
        # brick.yaml).
        outputs: {lift: CL, drag: 0, side_force: CY, roll: Cl, pitch: Cm, yaw: Cn,
                  reference_area: SWING, span: BSPAN, chord: CBAR}
