"""simspace: launch-vehicle ascent simulation and optimisation from Python.

    import simspace
    m = simspace.Mission.load("examples/slv3/mission.yaml")
    m.set("launch.azimuth", "140 deg")      # a quantity's text, or a float in SI
    r = m.run(dof=6)
    r.trajectory["altitude"]                 # numpy array [m]
    r.summary["final_orbit"]                 # the content of summary.json

Values are SI (angles in radians) except in `summary`, which holds what summary.json holds
(its key suffixes and "unit" fields name the units). Bad input raises simspace.InputError,
carrying .file, .line and .key. Flights and optimisations release the GIL.
"""

import functools
import os

import numpy as np

from ._simspace import Atmosphere, InputError, NumericalError, __version__
from . import _simspace

__all__ = ["Atmosphere", "InputError", "Mission", "MonteCarloResult", "NumericalError",
           "OptimizationResult", "RunResult", "Trajectory", "design", "montecarlo", "optimize",
           "__version__"]


class Trajectory(dict):
    """The trajectory of a run: column name -> numpy array, one value per output row, in SI.

    The columns are those of trajectory.csv (docs/outputs.md), with `phase` (the phase of each
    row) after `time`, and the IIP columns when the mission has a range-safety pass. `units`
    maps each column to its SI unit ("rad", "m/s", "1" ...)."""

    def __init__(self, columns, units):
        super().__init__(columns)
        self.units = dict(units)

    def to_pandas(self):
        """The trajectory as a pandas.DataFrame (ImportError when pandas is not installed)."""
        import pandas
        return pandas.DataFrame(dict(self))


class RunResult:
    """A flown mission: `status` ("completed", "incomplete", "failed"), `message`,
    `trajectory` (a Trajectory), `summary` (dict: the content of summary.json) and `events`
    (a list of dicts: phase, name, kind, ends_phase, time [s], state: every column [SI])."""

    def __init__(self, flight):
        self._flight = flight
        self.status = flight.status
        self.message = flight.message

    # Converted on first use, then kept: a flight whose trajectory is not read costs no copy.
    @functools.cached_property
    def trajectory(self):
        return Trajectory(*self._flight.trajectory_columns())

    @functools.cached_property
    def summary(self):
        return self._flight.summary()

    @functools.cached_property
    def events(self):
        return self._flight.events()

    def __repr__(self):
        return f"<simspace.RunResult {self.status}: {self.message}>"


class Mission:
    """A mission file, loaded and built; its numeric keys can be set and read, and it can be
    flown any number of times. Create it with Mission.load(path)."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, path):
        """Reads and builds the mission file `path` (simspace.InputError on bad input)."""
        return cls(_simspace._Mission(os.fspath(path)))

    def set(self, key, value):
        """Sets the numeric mission key `key` ("launch.azimuth", "phases[1].end.time",
        "vehicle.payload.mass"): `value` is a quantity's text ("140 deg", checked against the
        key's dimension) or a number in SI (radians for an angle). A value the mission rejects
        raises simspace.InputError and leaves the mission as it was."""
        if isinstance(value, str):
            self._core.set(key, value)
        else:
            self._core.set(key, float(value))

    def get(self, key):
        """The value of numeric key `key` now, in SI (radians for an angle)."""
        return self._core.get(key)

    @property
    def file(self):
        """The mission file, as given to load."""
        return self._core.file

    @property
    def keys(self):
        """The keys set or read so far, in that order."""
        return self._core.keys

    def run(self, dof=None):
        """Flies the mission as `simspace run` does (with its range-safety pass) in `dof`
        degrees of freedom (3 or 6; None: as the file says) and returns a RunResult. The GIL
        is released while it flies: threads may fly several missions at once."""
        if dof not in (None, 3, 6):
            raise ValueError(f"dof must be 3 or 6, got {dof!r}")
        return RunResult(self._core.run(dof or 0))


class OptimizationResult:
    """A solved trajectory NLP: `converged`, `message`, `values` (design variable -> optimum
    [SI]), `summary` (dict: the content of the summary.json written), `history` (one dict per
    outer iteration: iteration, runs, objective [SI], max_violation, values, constraints) and
    `out_dir` (where mission.yaml, history.csv, summary.json and trajectory.csv were written)."""

    def __init__(self, raw, out_dir):
        self.summary = raw["summary"]
        self.history = raw["history"]
        names = [v["name"] for v in self.summary["design_variables"]]
        self.values = dict(zip(names, raw["values"]))
        self.converged = bool(self.summary["converged"])
        self.message = self.summary["message"]
        self.out_dir = out_dir

    def __repr__(self):
        state = "converged" if self.converged else "not converged"
        return f"<simspace.OptimizationResult {state}: {self.message}>"


def optimize(problem, out_dir=None):
    """Solves the trajectory NLP of the problem file `problem` (level 2, docs/optimization.md)
    as `simspace optimize --level 2` does, writing its outputs into `out_dir` (default
    out/<problem name>), and returns an OptimizationResult."""
    problem = os.fspath(problem)
    if out_dir is None:
        out_dir = os.path.join("out", os.path.splitext(os.path.basename(problem))[0])
    out_dir = os.fspath(out_dir)
    return OptimizationResult(_simspace._optimize(problem, out_dir), out_dir)


def design(requirements, out_dir=None, progress=None):
    """Designs a vehicle and its ascent from the requirements file `requirements`
    (docs/design.md): levels 1, 2 and 3 as `simspace design` runs them, writing vehicle.yaml,
    mission.yaml, levels.csv and summary.json into `out_dir` (default out/<requirements
    name>). `progress`, if given, is called with each progress line (one per level, level-3
    pass and step). The GIL is released while the job runs. Returns summary.json as a dict:
    "met" (the written design reaches the orbit in 6-DOF and keeps every limit), "message",
    "liftoff_mass_kg", "payload_kg", "levels" (one dict per row of levels.csv),
    "six_dof_runs", "seconds"."""
    requirements = os.fspath(requirements)
    if out_dir is None:
        out_dir = os.path.join("out", os.path.splitext(os.path.basename(requirements))[0])
    return _simspace._design(requirements, os.fspath(out_dir), progress)


class MonteCarloResult:
    """A flown campaign: `statistics` (dict: the content of statistics.json, per output its
    mean, sd, min, max and percentiles, the limits' fractions and the ellipses), `flown` and
    `resumed` (samples), `wall_time_s`, `paths` (the files written) and `out_dir`.
    `samples()` reads samples.csv back as a dict of numpy arrays (by column)."""

    def __init__(self, raw, out_dir):
        self.statistics = raw["statistics"]
        self.flown = raw["flown"]
        self.resumed = raw["resumed"]
        self.wall_time_s = raw["wall_time_s"]
        self.paths = list(raw["paths"])
        self.out_dir = out_dir

    def samples(self):
        """samples.csv as a dict: column name -> numpy array (numbers) or list (text)."""
        import csv
        with open(os.path.join(self.out_dir, "samples.csv"), newline="") as f:
            rows = list(csv.reader(f))
        header, body = rows[0], rows[1:]
        out = {}
        for k, name in enumerate(header):
            column = [r[k] for r in body]
            try:
                out[name] = np.array([float(v) if v != "" else np.nan for v in column])
            except ValueError:
                out[name] = column
        return out

    def __repr__(self):
        return f"<simspace.MonteCarloResult {self.flown} samples flown in {self.out_dir}>"


def montecarlo(campaign, out_dir=None, samples=None, seed=None, threads=0, resume=False):
    """Flies the campaign file `campaign` (docs/montecarlo.md) on this process's threads
    (`threads`, 0: all cores; the GIL is released meanwhile), as `simspace montecarlo` does,
    writing samples.csv, statistics.json and the maps into `out_dir` (default
    out/<campaign name>); `samples` and `seed` override the file. Returns a MonteCarloResult.
    Same seed, same statistics on any thread count."""
    campaign = os.fspath(campaign)
    if out_dir is None:
        out_dir = os.path.join("out", os.path.splitext(os.path.basename(campaign))[0])
    out_dir = os.fspath(out_dir)
    raw = _simspace._montecarlo(campaign, out_dir, -1 if samples is None else int(samples),
                                -1 if seed is None else int(seed), int(threads), bool(resume))
    return MonteCarloResult(raw, out_dir)
