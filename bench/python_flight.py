#!/usr/bin/env python3
"""The Python side of the module's overhead (docs/performance.md): the SLV-3 mission flown by
simspace.Mission.run, 6-DOF and 3-DOF, timed as bench_mission_flight times the same flight in
C++; with and without reading the trajectory as numpy arrays and the summary as a dict.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_flight.py [repeats]
"""

import pathlib
import statistics
import sys
import time

import simspace

MISSION = pathlib.Path(__file__).resolve().parents[1] / "examples" / "slv3" / "mission.yaml"


def timed(fn, repeats):
    fn()  # the first flight builds the process-wide caches, as the C++ benchmark's warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    for dof in (6, 3):
        # The dof set as a key builds the mission once, as the C++ benchmark builds it.
        m = simspace.Mission.load(MISSION)
        m.set("simulation.dof", dof)
        run_only = timed(m.run, repeats)
        with_results = timed(lambda: (lambda r: (r.trajectory, r.summary))(m.run()), repeats)
        print(f"slv3 {dof}-DOF: run {run_only[0] * 1e3:.1f} ms median ({run_only[1] * 1e3:.1f} min); "
              f"run + trajectory + summary {with_results[0] * 1e3:.1f} ms median "
              f"({with_results[1] * 1e3:.1f} min)")


if __name__ == "__main__":
    main()
