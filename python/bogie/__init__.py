"""bogie: hunting of railway bogies, from Python (NumPy, pandas, Jupyter).

A thin layer over the C++ library the `bogie` command uses: the same scenario files, models and
analyses, the same numbers. SI units everywhere (m, s, rad, N, m/s, Hz).

    import bogie, numpy as np
    s = bogie.load_scenario("examples/scenarios/straight.yaml", model="reference")
    bogie.linear_critical_speed(s, np.arange(100, 130.01, 0.5)).speed_mps   # 117.28
    r = bogie.simulate(s.with_values({"end_time_s": 2.0}))
    r.states["q1"]                                                          # NumPy array [m]

Long runs release the GIL and stop cleanly on Ctrl-C (KeyboardInterrupt). Errors are
bogie.InputError (file, line), bogie.DerailmentError (time_s, wheelset), bogie.SolverError.
"""

import os as _os
import sys as _sys

try:
    import numpy as _np
except ImportError:  # pragma: no cover - depends on the interpreter
    # Debian's python3-numpy is installed for Debian's Python; an interpreter of the same version
    # earlier on PATH (pyenv, a venv without site packages) is given the folder the build found it
    # in, so that `import bogie, numpy` works with either.
    from ._build_info import NUMPY_SITE as _NUMPY_SITE, PYTHON_VERSION as _PYTHON_VERSION

    if _NUMPY_SITE and tuple(_sys.version_info[:2]) == _PYTHON_VERSION:
        _sys.path.append(_NUMPY_SITE)
    import numpy as _np

from . import _bogie
from ._errors import BogieError, DerailmentError, InputError, SolverError

__version__ = _bogie.version
__all__ = [
    "Scenario", "Result", "Table", "load_scenario", "simulate", "equilibrium", "eigenvalues",
    "linear_critical_speed", "nonlinear_critical_speed", "bifurcation", "conicity",
    "BogieError", "InputError", "DerailmentError", "SolverError",
]


def _value_text(v):
    """A Python value as the text of `--set KEY=VALUE` (YAML): floats exactly (repr)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (float, _np.floating)):
        return repr(float(v))
    if isinstance(v, (int, _np.integer)):
        return str(int(v))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value_text(x) for x in v) + "]"
    return str(v)


class Scenario:
    """A scenario file with overrides (the command's `--set`), validated when made.

    Attributes (read-only): path, model, overrides, and the scenario's values: name,
    speed_mps, end_time_s, output_step_s, radius_m (None: straight), superelevation_deg,
    table, parameter_set, parameters (the effective parameter set, overrides applied).
    """

    def __init__(self, path, model=None, overrides=()):
        self.path = str(path)
        self._model_override = model or ""
        self.overrides = list(overrides)
        self._info = _bogie.load_scenario(self.path, self.overrides, self._model_override)
        self.model = self._info["model"]  # the override, else the file's

    def with_values(self, values):
        """A new scenario with dotted keys overridden, e.g. {'end_time_s': 2.0,
        'track.radius_m': 2000, 'parameters.k1_N_per_m': 3.646e6} (the keys of `--set`)."""
        extra = [f"{k}={_value_text(v)}" for k, v in dict(values).items()]
        return Scenario(self.path, self._model_override, self.overrides + extra)

    def __getattr__(self, name):
        info = self.__dict__.get("_info")
        if info is not None and name in info:
            return info[name]
        raise AttributeError(name)

    def __repr__(self):
        return (f"Scenario({self.path!r}, model={self._info['model']!r}, "
                f"overrides={self.overrides!r})")

    def _args(self):
        return self.path, self.overrides, self._model_override


def load_scenario(path, model=None):
    """Reads and validates a scenario YAML file; model: 'reference' | 'simbody' | None (the
    file's). Raises InputError naming the file and line."""
    return Scenario(path, model)


class Result:
    """A simulation: states and contacts as dicts of NumPy arrays by column name (the columns of
    states.csv and contact.csv: 't' [s], then the model's states and contact quantities [SI]),
    and run, the run.json dict."""

    def __init__(self, raw):
        self.columns = list(raw["columns"])
        self.contact_columns = list(raw["contact_columns"])
        s, c = raw["states"], raw["contacts"]
        self.states = {name: s[:, i].copy() for i, name in enumerate(self.columns)}
        self.contacts = {name: c[:, i].copy() for i, name in enumerate(self.contact_columns)}
        self.run = raw["run"]

    @property
    def t(self):
        return self.states["t"]

    def to_pandas(self, which="states"):
        """A pandas DataFrame of the states ('states') or contacts ('contacts'); needs pandas."""
        import pandas  # noqa: deferred, optional

        data = self.states if which == "states" else self.contacts
        return pandas.DataFrame(data)

    def __repr__(self):
        return f"Result({len(self.t)} outputs, t = {self.t[0]:g} .. {self.t[-1]:g} s)"


def simulate(scenario):
    """Simulates the scenario for its end_time_s. Raises DerailmentError (time_s, wheelset,
    result: the outputs up to then) or SolverError, as the command exits 3 or 4."""
    raw = _bogie.simulate(*scenario._args())
    result = Result(raw)
    if raw["derailed"]:
        raise DerailmentError(raw["derailment_message"], time_s=raw["derailment_time_s"],
                              wheelset=raw["derailed_wheelset"], result=result)
    if raw["solver_failed"]:
        raise SolverError(raw["solver_message"], time_s=float(result.t[-1]) if len(result.t) else
                          float("nan"), result=result)
    return result


def equilibrium(scenario):
    """The settled equilibrium (`bogie equilibrium`): a dict of the columns of equilibrium.csv
    (every position NAME_UNIT, residual, hunting_real_part_per_s, stable, ...) and 'verdict'."""
    return _bogie.equilibrium(*scenario._args())


def eigenvalues(scenario, speed_mps):
    """Eigenvalues at the equilibrium at one speed: a dict of arrays (eigenvalues [1/s],
    frequency_Hz, damping_ratio, wheelset_energy_share, dominant_state) and 'hunting' (the
    least-damped hunting eigenvalue, or None)."""
    return _bogie.eigenvalues(*scenario._args(), float(speed_mps))


class _Record:
    def __init__(self, d):
        self.__dict__.update(d)

    def __repr__(self):
        keys = ", ".join(f"{k}={v!r}" for k, v in self.__dict__.items()
                         if not isinstance(v, (dict, list)))
        return f"{type(self).__name__}({keys})"


class LinearCriticalSpeed(_Record):
    """found, speed_mps, frequency_Hz (NaN when not found), message."""


class NonlinearCriticalSpeed(_Record):
    """speed_mps, measured (False: supercritical, taken as the linear one), linear_speed_mps,
    linear_frequency_Hz, bifurcation, lines, report (critical_speed.json's dict)."""


class BifurcationDiagram(_Record):
    """hopf_speed_mps, hopf_frequency_Hz, fold_speed_mps, failed, stop_reason, lines, report."""


def linear_critical_speed(scenario, speeds):
    """Eigenvalue scan over speeds [m/s] (ascending), the hunting crossing bisected to
    0.01 m/s (`bogie eigen --speeds`)."""
    return LinearCriticalSpeed(_bogie.linear_critical_speed(
        *scenario._args(), [float(v) for v in _np.asarray(speeds, dtype=float).ravel()]))


def nonlinear_critical_speed(scenario):
    """The speed ramp down the hunting attractor (`bogie critical-speed --nonlinear --linear`).
    Raises SolverError when no critical speed is found."""
    return NonlinearCriticalSpeed(_bogie.nonlinear_critical_speed(*scenario._args()))


def bifurcation(scenario, out, from_speed=None, to_speed=None, stop_at_fold=True, threads=2,
                plots=False):
    """The bifurcation diagram (`bogie bifurcation`), its files written into the folder out."""
    return BifurcationDiagram(_bogie.bifurcation(
        *scenario._args(), str(out), from_speed, to_speed, bool(stop_at_fold), int(threads),
        bool(plots)))


class Table:
    """An RSGEO contact table (13 columns, SI; see `bogie table info`)."""

    columns_names = _bogie.column_names()
    units = _bogie.column_units()

    def __init__(self, native):
        self._t = native

    @classmethod
    def read(cls, name_or_path):
        """A table by name (data/tables: report-equivalent, s1002-60e1) or path."""
        return cls(_bogie.Table.read(str(name_or_path)))

    @classmethod
    def from_columns(cls, columns, source="<python>"):
        """A table from a dict of the 13 columns (names as Table.columns_names), validated."""
        rows = _np.column_stack([_np.asarray(columns[n], dtype=float) for n in cls.columns_names])
        return cls(_bogie.Table.from_rows(rows, source))

    @property
    def columns(self):
        rows = self._t.rows()
        return {n: rows[:, i].copy() for i, n in enumerate(self.columns_names)}

    def interpolate(self, y_m, method="linear"):
        """All 13 columns at lateral displacement y_m [m] (left-wheel convention); raises
        DerailmentError outside the table."""
        return self._t.interpolate(float(y_m), method)

    def write(self, path, comment=""):
        """Writes the 13-column file (17 significant digits: read(write(t)) is t bit for bit)."""
        self._t.write(str(path), comment)

    source = property(lambda self: self._t.source)
    y_min_m = property(lambda self: self._t.y_min_m)
    y_max_m = property(lambda self: self._t.y_max_m)
    step_m = property(lambda self: self._t.step_m)

    def __len__(self):
        return len(self._t)

    def __repr__(self):
        return f"Table({self.source!r}, {len(self)} rows, y {self.y_min_m:g} .. {self.y_max_m:g} m)"


def conicity(table, amplitudes_m):
    """Equivalent conicity of a table's Delta r(y) (`bogie table conicity`) at wheelset lateral
    amplitudes [m]: a dict of arrays amplitude_m, klingel, harmonic, centre_m and valid."""
    t = table if isinstance(table, Table) else Table.read(table)
    return _bogie.conicity(t._t, [float(a) for a in _np.atleast_1d(amplitudes_m)])
