name: SLV-3 launch azimuth clear of a keep-out zone
description: >
  The least launch azimuth (the one closest to the corridor's east side) for which the
  instantaneous impact point and every spent part of the SLV-3 flight stay out of the keep-out
  zone `exclusion_box` of slv3_keep_out_mission.yaml: the zone's margin (the signed distance to
  its edge, positive outside; docs/range-safety.md) is a constraint like any other. Nominally
  (135 deg) the IIP and the second stage fall some 40 km inside the zone; the optimum moves
  them out to its edge.

mission: slv3_keep_out_mission.yaml

runs:
  dof: 3
  set:
    # Fixed steps, as in slv3_max_payload.yaml, so that runs vary smoothly with the azimuth;
    # the drag-included IIP and the files are not needed by the margin.
    simulation.integrator: {method: rk4, step: 0.5 s}
    simulation.event_tolerance: 1e-9 s
    phases[8].integrator: {step: 5 s}
    range_safety.iip.drag: false

design_variables:
  - {name: azimuth, key: launch.azimuth, lower: 130 deg, upper: 150 deg, scale: 1 deg}

objective: {minimise: azimuth}

constraints:
  - {name: clear_of_box, variable: range_safety.exclusion_box.margin, min: 0 km,
     tolerance: 0.05 km, scale: 10 km}

solver:
  method: "nlopt:LD_SLSQP"
  max_outer: 40
  differences: forward
  gradient_tol: 1e-6
  x_tol: 1e-8
