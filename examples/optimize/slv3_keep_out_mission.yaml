name: SLV-3 mission with a keep-out zone where its second stage falls
description: >
  examples/slv3/mission.yaml with one more range-safety zone: a keep-out box 300 km long and 100 km wide (a made-up
  exclusion area, e.g. a fishing ground closed on launch day) about 900 km down-range, lying
  across the nominal track where the spent second stage and the heat shield come down. At the
  nominal azimuth of 135 deg the IIP and both parts fall inside it; examples/optimize/
  slv3_keep_out.yaml finds the least launch azimuth that keeps them out.
include: [../slv3/mission.yaml]
range_safety:
  keep_out:
    - name: sri_lanka
      polygon: [[9.8 deg, 80.0 deg], [9.0 deg, 81.3 deg], [7.5 deg, 82.0 deg], [6.0 deg, 81.9 deg],
                [5.9 deg, 80.5 deg], [6.5 deg, 79.8 deg], [8.3 deg, 79.7 deg], [9.8 deg, 80.0 deg]]
    - name: exclusion_box
      # 300 km along the track, 100 km across it.
      polygon: [[8.92 deg, 85.53 deg], [6.98 deg, 87.43 deg], [6.32 deg, 86.72 deg],
                [8.26 deg, 84.82 deg], [8.92 deg, 85.53 deg]]
