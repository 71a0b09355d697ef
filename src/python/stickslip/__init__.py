"""stickslip: drill-string torsional stick-slip, simulated, shown and measured.

The same engine as the ``stickslip`` command, from Python::

    import stickslip
    sc = stickslip.Scenario.load("scenarios/nominal.json")
    runs = stickslip.simulate(sc)                      # every controller of the scenario
    runs["pid"].metrics["ssi"], runs["pid"].trace["omega_b"]   # a dict, numpy arrays

Bring your own controller: any object with a ``sample_rate_hz`` attribute and
``__call__(m) -> torque_Nm``, where ``m`` is a :class:`Measurement`::

    class MyPi:
        sample_rate_hz = 100
        def reset(self, design):           # optional: called at the start of each run
            self.integral = 0.0
        def __call__(self, m):
            e = m.omega_ref - m.omega_r
            self.integral += e * m.dt_s
            return 600 * e + 1900 * self.integral

    runs = stickslip.simulate(sc, controllers={"mine": MyPi(), "tf-smc-pid": None})

The torque is held between samples (zero-order hold) and clipped by the torque limit. Also
:func:`map` (stick-slip maps), :func:`modes`, :func:`frame` (an RGB image), :func:`video`,
:func:`report` and :class:`Simulation` (step the plant yourself). Units are SI throughout.
Bad input raises :class:`InputError` (a ValueError) naming the file or key and JSON path.
"""
import io as _io
import os as _os
import pathlib as _pathlib

import numpy as _np

from ._stickslip import (  # noqa: F401  (the public names)
    ControllerError,
    Design,
    InputError,
    Measurement,
    Scenario,
    Simulation,
    SimulationError,
    __version__,
)
from . import _stickslip as _core

__all__ = [
    "Scenario", "Simulation", "Measurement", "Design", "Result", "Results",
    "simulate", "modes", "map", "frame", "video", "report",
    "InputError", "SimulationError", "ControllerError", "__version__",
]


def _scenario(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, _os.PathLike)):
        return Scenario.load(_os.fspath(scenario))
    if isinstance(scenario, dict):
        return Scenario.from_dict(scenario)
    raise TypeError("scenario: expected a stickslip.Scenario, a path or a dict, found %s" % type(scenario).__name__)


class Result:
    """One controller's run.

    Attributes:
        controller: its name in the scenario.
        metrics: dict of the metric keys of ``stickslip simulate --json`` (``ssi``,
            ``p2p_rad_s``, ``overshoot_pct``, ``settling_time_s``, ``stick_fraction``,
            ``stick_events``, ``torque_max_Nm``, ``torque_rms_Nm``, ``itae``,
            ``observer_rmse_rad_s``, ``suppressed``, ``reference_rad_s``,
            ``oscillation_p2p_rad_s``, ``utr``, ``torque_limited_s``); None where a metric does
            not exist.
        trace: dict of numpy arrays under the JSON trace keys (``t_s``, ``omega_r``,
            ``omega_b``, ``twist``, ``phi_r``, ``phi_b``, ``T_m``, ``T_f``, ``omega_b_hat``,
            ``T_f_hat``, ``omega_ref``, ``T_t``; ``stuck`` as bool), and ``rate_hz``.
            With ``nodes=True`` on a string: ``node_speed``, ``element_twist``,
            ``element_torque`` (samples x nodes or elements).
        gains: the gains it ran with. law: for a plugin or Python controller its sample
            rate and origin (a plugin's path and SHA-256), else None. observer: the
            observer's gains and poles.
    """

    def __init__(self, run):
        self.controller = run["controller"]
        self.metrics = run["metrics"]
        self.trace = run["trace"]
        self.gains = run["gains"]
        self.law = run["law"]
        self.observer = run["observer"]

    def to_pandas(self):
        """The trace as a pandas DataFrame, one row per sample (needs pandas)."""
        import pandas as pd

        columns = {k: v for k, v in self.trace.items() if isinstance(v, _np.ndarray) and v.ndim == 1}
        return pd.DataFrame(columns)

    def __repr__(self):
        m = self.metrics
        verdict = "suppressed" if m["suppressed"] else "stick-slip"
        ssi = "-" if m["ssi"] is None else "%.4f" % m["ssi"]
        return "<stickslip.Result %s: SSI %s (%s), %d samples at %g Hz>" % (
            self.controller, ssi, verdict, len(self.trace["t_s"]), self.trace["rate_hz"])


class Results(dict):
    """The runs of one call, by controller name, in the order they ran."""

    def metrics(self):
        """The metrics of every run as a pandas DataFrame, one row per controller (needs pandas).

        Numbers are float64 (NaN where a metric does not exist), ``stick_events`` int64 and
        ``suppressed`` bool, so that ``describe()`` and arithmetic treat them as numbers.
        """
        import pandas as pd

        df = pd.DataFrame.from_dict({name: r.metrics for name, r in self.items()}, orient="index")
        for column in df.columns:
            if df[column].dtype == object:  # a metric that is None in some run (or all)
                df[column] = df[column].astype("float64")
        return df

    def __repr__(self):
        return "Results(%s)" % ", ".join(repr(r) for r in self.values())


def simulate(scenario, controllers=None, *, rate_hz=None, nodes=False, autodriller=None):
    """Runs controllers on a scenario; returns :class:`Results` (name -> :class:`Result`).

    Args:
        scenario: a :class:`Scenario`, or the path of a scenario file.
        controllers: None for the scenario's own; a list of their names; or a dict from
            name to None (the scenario's), a block as in a scenario file (a built-in's
            gains, e.g. ``{"K_p": 600, "K_i": 1900, "K_d": 0}`` under ``"pid"``, or a
            plugin ``{"plugin": "law.so", "sample_rate_hz": 100, "gains": {...}}``), or a
            Python controller: an object with ``sample_rate_hz`` (Hz) and ``__call__(m)``
            returning the torque in N m, ``m`` a :class:`Measurement`; an optional
            ``reset(design)`` gets the :class:`Design` at the start of each run.
        rate_hz: trace sample rate, a divisor of the step rate (default: the scenario's).
        nodes: string plants: add every node's speed, element twist and torque.
        autodriller: a Python autodriller in place of the scenario's (a string whose bit
            cuts rock, with ``plant.axial.autodriller``): an object with ``sample_rate_hz``
            and ``__call__(m)`` returning the block's lowering speed in m/s, held until the
            next sample and clipped to ``[0, max_speed_m_s]``; ``m.W_ob_N`` is the weight on
            bit the surface measures.

    Built-in and plugin controllers run in parallel without the GIL; Python controllers
    one run at a time. Raises InputError (bad input), SimulationError (the run diverged,
    with ``time_s``), ControllerError (a plugin's step failed, or a torque was not finite;
    with ``time_s``), or a Python controller's own exception with a note naming the
    controller and the time.
    """
    runs = _core.simulate(_scenario(scenario), controllers, rate_hz, nodes, autodriller)
    return Results((r["controller"], Result(r)) for r in runs)


def modes(scenario, count=5):
    """The plant's torsional natural frequencies, as ``stickslip modes --json`` prints them.

    Returns a dict: ``top_clamped`` and ``top_free`` lists of ``{"mode", "f_Hz",
    "omega_rad_s", "critical_rpm"}``, and ``step`` (highest mode, the longest stable RK4 step).
    ``count``: 1 to 400 modes of each (InputError outside, as ``--count``).
    """
    return _core.modes(_scenario(scenario), count)


def _csv_columns(text):
    import csv

    rows = list(csv.reader(_io.StringIO(text)))
    header, rows = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        values = [row[i] for row in rows]
        if name in _TEXT_COLUMNS:
            columns[name] = _np.array(values)
        elif name in _FLAG_COLUMNS:
            columns[name] = _np.array([v == "true" for v in values])
        elif name in _COUNT_COLUMNS and all(values):
            columns[name] = _np.array([int(v) for v in values], dtype=_np.int64)
        else:
            columns[name] = _np.array([float(v) if v not in ("", "null") else _np.nan for v in values])
    return columns


# map.csv's columns that are not reals: text, true/false, and an uncertain plant's sample counts.
_TEXT_COLUMNS = ("controller", "error", "sample_error")
_FLAG_COLUMNS = ("suppressed", "robust")
_COUNT_COLUMNS = ("samples", "stick_slip", "torsional_oscillation", "bit_bounce", "samples_diverged", "samples_failed")


def _jobs(jobs, threads):
    """``jobs``, or ``threads``, its former name (as the CLI's --threads for --jobs)."""
    if threads is None:
        return jobs
    if jobs:
        raise TypeError("give jobs or threads (its former name), not both")
    return threads


def map(spec, controllers=None, *, base_dir=None, jobs=0, threads=None):  # noqa: A001 (stickslip.map, as the command)
    """A stick-slip map: every controller over a grid of operating points or gain scales.

    Args:
        spec: the path of a map file, or a dict with its keys (its scenario path then
            relative to base_dir, default the current directory).
        controllers: more controllers, as for :func:`simulate` (a dict), added to the map's
            (one of the same name is replaced). Python controllers run one at a time, one
            object for every cell: they need ``reset(design)`` to start each run afresh.
        jobs: worker threads, 0 for every core (results do not depend on it); ``threads``
            is its former name.

    Returns a pandas DataFrame with the columns of map.csv, one row per controller and cell
    (under an uncertain plant, docs/maps.md, also each run's sample counts: ``samples``,
    ``stick_slip``, ``p_stick_slip`` with its 95 % interval ``p_low``, ``p_high``, the same
    for torsional oscillation, ``robust``, ...);
    ``df.attrs["envelope"]`` holds each controller's envelope figures, ``df.attrs["map"]``
    the rest of map.json. Without pandas: ``{"cells": {column: numpy array},
    "envelope": {...}}``.

    A run whose controller fails (a Python controller raising, a plugin's step returning
    non-zero or crashing in its code, a non-finite torque) fails its cell alone: its row has
    ``failed_at_s`` and ``error`` and no metrics, the map goes on, and a RuntimeWarning says
    how many failed. Ctrl-C (KeyboardInterrupt) still stops the whole map.
    """
    if not isinstance(spec, dict):
        spec = _os.fspath(spec)
    out = _core.map(spec, None if base_dir is None else _os.fspath(base_dir), controllers, _jobs(jobs, threads))
    info = {k: v for k, v in out["json"].items() if k != "cells"}
    failed = sum(e["failed_runs"] for e in info["envelope"].values())
    if failed:
        import warnings

        runs = len(out["json"]["cells"]) * len(info["controllers"])
        warnings.warn(f"{failed} of {runs} map runs failed; their rows hold failed_at_s and error, the other runs "
                      "are complete", RuntimeWarning, stacklevel=2)
    try:
        import pandas as pd
    except ImportError:
        return {"cells": _csv_columns(out["csv"]), "envelope": info["envelope"]}
    df = pd.read_csv(_io.StringIO(out["csv"]), float_precision="round_trip")
    df.attrs["envelope"] = info["envelope"]
    df.attrs["map"] = info
    return df


def frame(scenario, time, controller=None, quad=False, size=(1280, 720), controllers=None):
    """The video frame at simulated time ``time`` (s) as an (H, W, 3) uint8 RGB array.

    The same pixels as ``stickslip frame``. ``controller`` picks one run (single view);
    ``quad`` shows them all side by side (the default when there are several);
    ``controllers`` as for :func:`simulate`. Loads the renderer (OSMesa) on first use.
    """
    return _core.frame(_scenario(scenario), float(time), controllers, controller, quad, tuple(size))


def video(scenario, out, controller=None, quad=False, size=(1280, 720), fps=30, crf=20, preset="medium",
          speed=1.0, jobs=0, controllers=None, *, threads=None):
    """Writes an H.264/MP4 video of the rig and live plots to ``out``; returns its path.

    The options are those of ``stickslip video`` (``jobs``: x264 threads, 0 for 2; ``threads``
    is its former name); ``controllers`` as for :func:`simulate`. Ctrl-C stops it and leaves
    no file.
    """
    _core.video(_scenario(scenario), _os.fspath(out), controllers, controller, quad, tuple(size), fps, crf, preset,
                float(speed), _jobs(jobs, threads))
    return _pathlib.Path(out)


def report(report=None, out="out/report", controllers=None, jobs=0, no_videos=False, no_maps=False):
    """Builds a comparison report (pages, videos, data, index.html) in the folder ``out``.

    ``report``: a report file (default: the paper's). ``controllers``: a dict of Python
    controllers to compare on every closed-loop scenario beside the report's own (they
    appear on the pages and in the videos; the maps keep the report file's controllers);
    each needs ``reset(design)``, since one object runs every scenario. ``no_videos`` and
    ``no_maps`` leave out the videos and the maps (as ``--no-videos`` and ``--no-maps``).
    Returns the folder's path.
    """
    _core.report(_os.fspath(out), None if report is None else _os.fspath(report), controllers, jobs, no_videos,
                 no_maps)
    return _pathlib.Path(out)
