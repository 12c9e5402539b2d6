# The NESC cannonball read directly from its DAVE-ML models (docs/dave-ml.md): the same vehicle
# as sphere.yaml. The models are the NESC originals in the shared validation folder.

vehicle:
  stages:
    - name: sphere
      dave_ml:
        file: ../../../../shared/validation/nesc/models/cannonball_inertia.dml
        outputs: {mass: XMASS, cg_x: DXCG, cg_y: DYCG, cg_z: DZCG,
                  ixx: XIXX, iyy: XIYY, izz: XIZZ, ixy: XIXY, ixz: XIZX, iyz: XIYZ}
  aerodynamics:
    - name: sphere
      dave_ml:
        file: ../../../../shared/validation/nesc/models/cannonball_aero.dml
        outputs: {lift: CL, drag: CD, side_force: CY, roll: Cl, pitch: Cm, yaw: Cn,
                  reference_area: SWING}
        # The model defines no reference lengths; with no moment coefficients they scale
        # nothing, so the diameter serves both (as sphere.yaml).
        span: 0.5 ft
        chord: 0.5 ft
