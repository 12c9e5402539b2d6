#!/usr/bin/env python3
"""The SLV-3 mission flown from Python: the orbit against the launch azimuth, a look at the
flight's numbers, and the atmosphere the vehicle climbs through. Notebook-style: each block
stands on its own in a cell.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/slv3_azimuth.py
"""

import math
import pathlib

import numpy as np

import simspace

MISSION = pathlib.Path(__file__).resolve().parents[1] / "slv3" / "mission.yaml"

# %% Load the mission and fly it as the file says (6-DOF).
m = simspace.Mission.load(MISSION)
r = m.run()
orbit = r.summary["final_orbit"]
print(f"{r.status}: {r.message}")
print(f"perigee {orbit['perigee_altitude_m'] / 1e3:.1f} km, apogee "
      f"{orbit['apogee_altitude_m'] / 1e3:.1f} km, inclination {orbit['inclination_deg']:.2f} deg")

# %% The trajectory is a dict of numpy arrays in SI.
tr = r.trajectory
k = int(np.nanargmax(tr["qbar"]))
print(f"max qbar {tr['qbar'][k] / 1e3:.1f} kPa at t = {tr['t'][k]:.1f} s, "
      f"Mach {tr['mach'][k]:.2f}, altitude {tr['altitude'][k] / 1e3:.1f} km")
for e in r.events:
    if e["kind"] == "burnout":
        print(f"  {e['name']:<28} t = {e['time']:7.2f} s  v = {e['state']['v_inertial']:7.1f} m/s")

# %% The inclination against the launch azimuth, in 3-DOF (fast).
for azimuth_deg in (120, 135, 150):
    m.set("launch.azimuth", f"{azimuth_deg} deg")
    o = m.run(dof=3).summary["final_orbit"]
    print(f"azimuth {azimuth_deg} deg: inclination {o['inclination_deg']:.2f} deg, "
          f"perigee {o['perigee_altitude_m'] / 1e3:.1f} km")

# %% The atmosphere over the first 100 km.
h = np.linspace(0.0, 100e3, 11)
air = simspace.Atmosphere("us76")(h)
for alt, rho in zip(h, air["density"]):
    print(f"{alt / 1e3:5.0f} km  {rho:.4e} kg/m^3")

# %% As a pandas DataFrame, where pandas is installed.
try:
    frame = tr.to_pandas()
    print(frame[["t", "phase", "altitude", "v_inertial"]].tail())
except ImportError:
    print("pandas is not installed: the trajectory stays a dict of numpy arrays")

# %% Bad input names its file, line and key.
try:
    m.set("launch.azimuth", "140 kg")
except simspace.InputError as e:
    print(f"InputError at key {e.key}: {e.message}")
assert math.isfinite(m.get("launch.azimuth"))
