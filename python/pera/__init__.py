"""The PERA tracking bench as a Python library (docs/python.md).

Load a scenario (a file, YAML text or a mapping), vary it without reading a file again, run it in
memory, and read its trajectory as numpy arrays or a pandas DataFrame and its summary as a dict;
sweep a grid of values into a table; or use the controller on its own for your own robot.

    import pera
    s = pera.load_scenario("configs/paper_simulation.yaml", {"duration": 5})
    run = pera.run(s)
    run.summary["tracking_error"]["max_abs_after_settle_rad"]
    table = pera.sweep(s, {"controller.beta": [[40, 30, 30], [80, 60, 60]]})
"""
from __future__ import annotations

import itertools
import math
import numbers
from typing import Any, Mapping, Sequence

from ._pera import (  # noqa: F401  (the compiled part, re-exported)
    Controller,
    Run,
    Scenario,
    build_counts,
    data_dir,
    load_scenario,
    load_scenario_mapping,
    load_scenario_text,
    read_trajectory,
    run,
)
from . import _pera

__version__: str = _pera.__version__

__all__ = [
    "Controller", "Run", "Scenario", "SweepTable", "build_counts", "data_dir", "load_scenario",
    "load_scenario_mapping", "load_scenario_text", "read_trajectory", "run", "sweep",
]


class SweepTable(dict):
    """pera.sweep's table: column name -> numpy array (numbers) or list (anything else), one
    entry a run, the columns of `pera sweep`'s runs.csv: run, each parameter (its value as given;
    a vector's entries also as key[i], from 0), status, then the summary's metrics flattened
    (sections joined by '.', per-joint entries as [i], from 0, in joint_names' order)."""

    joint_names: list[str]

    def __init__(self, columns: dict[str, Any], joint_names: list[str]):
        super().__init__(columns)
        self.joint_names = joint_names

    def __len__(self) -> int:  # the number of runs, as a DataFrame's len
        return len(self["run"]) if "run" in self else 0

    @property
    def columns(self) -> list[str]:
        return list(self.keys())

    def to_pandas(self):
        """The table as a pandas.DataFrame (python3-pandas), joint names in attrs."""
        import pandas

        frame = pandas.DataFrame({k: list(v) if isinstance(v, list) else v for k, v in self.items()})
        frame.attrs["joint_names"] = list(self.joint_names)
        return frame


def _is_vector(value: Any) -> bool:
    if isinstance(value, (str, bytes, Mapping)):
        return False
    try:
        return all(isinstance(x, numbers.Real) and not isinstance(x, bool) for x in value)
    except TypeError:
        return False


def _column(values: list[Any]) -> Any:
    """Numbers (None for a run without the metric) as a float array with NaN; else a list."""
    import numpy

    if all(v is None or (isinstance(v, numbers.Real) and not isinstance(v, bool)) for v in values) \
            and any(v is not None for v in values):
        return numpy.array([math.nan if v is None else float(v) for v in values])
    return values


def sweep(scenario: Scenario, parameters: Mapping[str, Sequence[Any]], *,
          threads: int = 0) -> SweepTable:
    """Runs the grid of `parameters` ({key path: [values]}, the product of all, the first key
    varying slowest) over `scenario` and returns the table of its runs (SweepTable).

    Each run is scenario.with_overrides({key: value, ...}): no file is read again, and what its
    values do not change is compiled once (a sweep over a gain solves the inverse kinematics
    once). The runs go in memory on `threads` threads (0: every core), the GIL released; a run
    whose values make no valid scenario is `invalid`, one that fails `failed`, each with its
    `failure`. Ctrl-C in the main thread stops the sweep (KeyboardInterrupt)."""
    if not isinstance(scenario, Scenario):
        raise TypeError("sweep: expected a pera.Scenario, not " + type(scenario).__name__)
    keys = list(parameters)
    grids = []
    for key in keys:
        values = parameters[key]
        if isinstance(values, (str, bytes, Mapping)) or not hasattr(values, "__iter__"):
            raise TypeError(f"sweep: parameters[{key!r}]: expected a sequence of values")
        grids.append(list(values))
        if not grids[-1]:
            raise ValueError(f"sweep: parameters[{key!r}]: no values")
    points = list(itertools.product(*grids))
    records = _pera._run_variations(scenario, [dict(zip(keys, p)) for p in points], threads)
    columns: dict[str, list[Any]] = {"run": list(range(len(points)))}
    for i, key in enumerate(keys):
        values = [p[i] for p in points]
        columns[key] = [list(v) if _is_vector(v) else v for v in values]
        if all(_is_vector(v) for v in values):
            for j in range(max(len(list(v)) for v in values)):
                columns[f"{key}[{j}]"] = [list(v)[j] if j < len(list(v)) else None for v in values]
    columns["status"] = [status for status, _ in records]
    metrics: dict[str, list[Any]] = {}
    for r, (_, values) in enumerate(records):
        for name, value in values.items():
            metrics.setdefault(name, [None] * len(records))[r] = value
    columns.update(metrics)
    table = {name: (_column(values) if name not in keys else values)
             for name, values in columns.items()}
    import numpy

    table["run"] = numpy.arange(len(points))
    table["status"] = columns["status"]
    return SweepTable(table, list(scenario.joint_names))
