"""slidelab from Python: scenarios, runs, results as numpy and pandas, batches, compare, validate, render.

The C++ extension ``slidelab._slidelab`` does the work through the same functions as the ``slidelab``
command (same validation, messages, engines, files); this module adds what is Python's own: keyword
arguments, dicts, DataFrames. docs/python.md is the guide; every function has a docstring and a type
in ``__init__.pyi``.
"""
from __future__ import annotations

import csv
import io
import json
import os
import re
import shutil
import tempfile
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from . import _slidelab
from ._slidelab import InputError, Result, RunError, Scenario, UnsupportedError, __version__

__all__ = [
    "InputError", "UnsupportedError", "RunError", "Scenario", "Result", "Results", "load", "run", "batch",
    "compare", "validate", "render", "engines", "compiled_engines", "__version__",
]

DEFAULT_ENGINES = ("coupled", "decoupled", "newmark")  # slidelab run's default --engines


def engines() -> list[str]:
    """Every engine this build knows, compiled in or not (``slidelab engines``)."""
    return list(_slidelab.engines())


def compiled_engines() -> list[str]:
    """The engines this build can run."""
    return list(_slidelab.compiled_engines())


# ---- scenarios -------------------------------------------------------------------------------------

def _value_text(value: Any) -> str:
    """A --set value as the command would be given it: YAML scalars, floats to the last digit."""
    if value is None:
        return "~"
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (list, tuple, np.ndarray)):
        return json.dumps([float(v) if isinstance(v, (float, np.floating)) else v for v in np.asarray(value).tolist()])
    return str(value)


def load(path: str | os.PathLike[str], set: Mapping[str, Any] | None = None,
         unset: Iterable[str] | None = None) -> Scenario:
    """Loads and validates a scenario file, as ``slidelab run FILE --unset K --set K=V`` does.

    ``set`` maps dotted key paths (list items by index: ``body.plates.2.mass``) to values; ``unset``
    lists key paths removed first. Bad input raises InputError naming the file, line, key, rule and value.
    """
    values = [f"{key}={_value_text(value)}" for key, value in (set or {}).items()]
    return _slidelab.load_file(os.fspath(path), list(unset or []), values)


def _json_default(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot put a {type(value).__name__} in a scenario")


def _from_dict(cls: type, data: Mapping[str, Any], base_dir: str | os.PathLike[str] | None = None,
               source_name: str = "dict") -> Scenario:
    """A scenario from a dict keyed as the file is (docs/scenario.md), with the file's rules and messages.

    The excitation may be a record given as an array: ``{"kind": "record", "acceleration": array,
    "dt": 0.01, "units": "g", "scale": 1, "duration": 0, "tail": 0}`` (no file). Record files are
    found relative to ``base_dir`` (default: the working folder). Messages name ``dict`` and the key path.
    """
    data = dict(data)
    excitation = data.get("excitation")
    array_record = None
    if isinstance(excitation, Mapping) and "acceleration" in excitation:
        array_record = dict(excitation)
        # A placeholder the loader accepts; with_record replaces it with the array.
        data["excitation"] = {"kind": "pulse", "amplitude": 0.0, "length": 1.0}
    text = json.dumps(data, default=_json_default)
    try:
        scenario = _slidelab.load_text(text, source_name, os.fspath(base_dir) if base_dir is not None else ".")
    except InputError as error:
        # The line of the JSON text means nothing to the dict's user: the key path names the place.
        raise InputError(re.sub(r"^" + re.escape(source_name) + r":\d+(:\d+)?: ", source_name + ": ", str(error))) from None
    if array_record is None:
        return scenario
    known = {"kind", "acceleration", "dt", "units", "scale", "duration", "tail", "name"}
    unknown = sorted(set(array_record) - known)
    if unknown or array_record.get("kind", "record") != "record":
        raise InputError(f"{source_name}: excitation: an array record takes kind: record and "
                         f"{', '.join(sorted(known - {'kind'}))}" + (f" (unknown: {', '.join(unknown)})" if unknown else ""))
    if "dt" not in array_record:
        raise InputError(f"{source_name}: excitation.dt: required for a record given as an array (s, > 0)")
    return scenario.with_record(np.asarray(array_record["acceleration"], dtype=float), float(array_record["dt"]),
                                str(array_record.get("units", "g")), float(array_record.get("scale", 1.0)),
                                float(array_record.get("duration", 0.0)), float(array_record.get("tail", 0.0)),
                                str(array_record.get("name", "array")))


def _to_dict(self: Scenario) -> dict[str, Any]:
    """The resolved scenario, keyed as the file is (what a run JSON's ``scenario`` holds)."""
    return json.loads(self.to_json())


def _modes(self: Scenario) -> dict[str, Any]:
    """The fixed-base modes: frequencies and shapes, as ``slidelab modes --json`` prints them."""
    return json.loads(self.modes_json())


Scenario.from_dict = classmethod(_from_dict)
Scenario.to_dict = _to_dict
Scenario.modes = _modes
Scenario.__repr__ = lambda self: f"<slidelab.Scenario {self.name} from {self.source_file}>"


# ---- runs and results ------------------------------------------------------------------------------

class Results(list):
    """The Results of one run call, in the order of the engines; ``results["coupled"]`` picks one."""

    def __getitem__(self, key):  # type: ignore[override]
        if isinstance(key, str):
            for result in self:
                if result.engine == key:
                    return result
            raise KeyError(f"no result of engine '{key}' (engines: {', '.join(r.engine for r in self)})")
        return list.__getitem__(self, key)


def _as_scenario(scenario: Scenario | str | os.PathLike[str]) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else load(scenario)


def run(scenario: Scenario | str | os.PathLike[str], engines: Sequence[str] = DEFAULT_ENGINES) -> Results:
    """Runs the scenario through each engine, as ``slidelab run --engines`` does, and returns the Results.

    The GIL is released while C++ runs. An engine that cannot run the scenario raises UnsupportedError,
    a failed run RunError (the command's messages); nothing is written (Result.write does).
    """
    if isinstance(engines, str):
        engines = [name for name in engines.split(",") if name]
    return Results(_slidelab.run(_as_scenario(scenario), list(engines)))


def _channels(self: Result) -> dict[str, np.ndarray]:
    """Every channel, in CSV order, as read-only numpy views on the Result's storage (no copy)."""
    return {name: self.channel(name) for name in self.channel_names}


def _to_pandas(self: Result):
    """A DataFrame indexed by ``time`` (s) with the CSV's other columns (docs/outputs.md); a copy."""
    import pandas as pd
    names = self.channel_names
    frame = pd.DataFrame({name: self.channel(name) for name in names[1:]},
                         index=pd.Index(self.channel(names[0]), name=names[0]))
    return frame


def _events(self: Result) -> list[dict[str, Any]]:
    """The stick/slip events as the run JSON lists them: time (s), kind, direction."""
    return [{"time": time, "kind": kind, "direction": direction} for time, kind, direction in self.event_tuples()]


def _summary(self: Result) -> dict[str, Any]:
    """The summary, with the run JSON's keys and units (docs/outputs.md)."""
    return json.loads(self.summary_json())


def _to_json(self: Result) -> dict[str, Any]:
    """The whole run JSON ``slidelab run`` writes (scenario, units, settings, events, summary)."""
    return json.loads(self.run_json())


_write_files = Result.write


def _write(self: Result, out_dir: str | os.PathLike[str]) -> tuple[str, str]:
    """Writes DIR/<name>.<engine>.csv and .json, the bytes ``slidelab run`` writes; returns their paths."""
    return tuple(_write_files(self, os.fspath(out_dir)))


Result.write = _write
Result.channels = property(_channels)
Result.events = property(_events)
Result.summary = property(_summary)
Result.to_pandas = _to_pandas
Result.to_json = _to_json
Result.__getitem__ = lambda self, name: self.channel(name)
Result.__repr__ = lambda self: f"<slidelab.Result {self.scenario.name}.{self.engine}: {self.rows} rows>"


# ---- batch -----------------------------------------------------------------------------------------

_MANIFEST_COLUMNS = ["id", "record", "format", "dt", "units", "scale", "polarity", "ky_g", "engine", "set", "tail"]


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def _case_messages(messages: Iterable[str], count: int) -> str:
    """The manifest's 'cases:LINE:' as 'cases[i]' (line 1 is the header)."""
    out = []
    for message in messages:
        for line in range(count + 1, 1, -1):
            prefix = f"cases:{line}:"
            if message.startswith(prefix):
                message = f"cases[{line - 2}]:" + message[len(prefix):]
                break
        out.append(message)
    return "\n".join(out)


def batch(cases: Iterable[Mapping[str, Any]], scenario: Scenario | str | os.PathLike[str] | None = None,
          threads: int = 0):
    """Runs many cases as ``slidelab batch`` does and returns a DataFrame with results.csv's columns.

    Each case is a dict with the manifest's columns (docs/batch.md): ``id``, ``record`` (a file path, a
    ``stochastic:...`` spec, or a numpy array in ``units`` with ``dt``), ``format``, ``dt``, ``units``,
    ``scale``, ``polarity`` (normal, inverse, both), ``ky_g``, ``engine``, ``set`` (a dict of key paths
    or the column's ``k=v;k=v``), ``tail``; ``name`` names an array record in the results. ``scenario``
    is the base (default: the built-in rigid block). Cases run on ``threads`` threads (0: every core)
    with the GIL released; rows are in the cases' order (polarity both: normal, then inverse). Bad
    cases raise InputError naming ``cases[i]``, the column, rule and value, before anything runs.
    """
    import pandas as pd
    arrays: dict[str, np.ndarray] = {}
    shown: dict[str, str] = {}  # the record cell given to C++ -> the record column of the results
    cells: dict[int, str] = {}  # id of an array record -> its cell
    keep: list[Any] = []
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(_MANIFEST_COLUMNS)
    count = 0
    for index, case in enumerate(cases):
        count += 1
        unknown = sorted(set(case) - set(_MANIFEST_COLUMNS) - {"name"})
        if unknown:
            raise InputError(f"cases[{index}]: unknown column(s) {', '.join(unknown)} "
                             f"(known: {', '.join(_MANIFEST_COLUMNS)}, name)")
        row = dict(case)
        record = row.get("record")
        if isinstance(record, (np.ndarray, list, tuple)):
            # One cell per array object: its cases share one loaded record (read once, as the
            # command reads a file once), and its kmax is computed once.
            cell = cells.get(id(record))
            if cell is None:
                cell = cells[id(record)] = f"array:{len(arrays)}"
                arrays[cell] = np.ascontiguousarray(record, dtype=float)
                keep.append(record)  # its id stays unique while the cases are read
            shown[cell] = str(row.get("name", cell))
            row["record"] = cell
            row.setdefault("format", "column")
        elif record is not None:
            record = os.fspath(record)
            cell = record if record.startswith("stochastic:") else os.path.abspath(record)
            shown[cell] = record
            row["record"] = cell
        settings = row.get("set")
        if isinstance(settings, Mapping):
            row["set"] = ";".join(f"{key}={_value_text(value)}" for key, value in settings.items())
        writer.writerow([_cell(row.get(column)) for column in _MANIFEST_COLUMNS])

    if scenario is None:
        base_text, base_name, base_dir = _slidelab.BUILT_IN_BASE_SCENARIO, "built-in base scenario", "."
    elif isinstance(scenario, Scenario) and (not scenario.path or scenario.removals or scenario.values):
        if scenario.has_array_record:
            raise InputError(f"{scenario.source_file}: a batch's base scenario cannot hold an array record "
                             "(each case gives its record)")
        base_text, base_name, base_dir = scenario.to_json(), scenario.source_file, "."
    else:
        path = scenario.path if isinstance(scenario, Scenario) else os.fspath(scenario)
        with open(path, encoding="utf-8") as file:
            base_text = file.read()
        base_name, base_dir = path, os.path.dirname(path) or "."

    rows, bad = _slidelab.batch(text.getvalue(), "cases", base_text, base_name, base_dir, arrays, threads)
    if bad:
        raise InputError(_case_messages(bad, count))
    columns = _slidelab.RESULTS_HEADER.split(",")
    frame = pd.DataFrame([list(row) for row in rows], columns=columns)
    frame["record"] = [shown.get(cell, cell) for cell in frame["record"]]
    for column in ("permanent_sliding_m", "max_abs_sliding_m", "max_sliding_m", "ky_kmax"):
        frame[column] = frame[column].astype(float)  # None (left empty in results.csv) as NaN
    return frame


# ---- the verbs that write reports: compare, validate, render ----------------------------------------

def _samples_file(scenario: Scenario, excitation: dict[str, Any], folder: str) -> dict[str, Any]:
    """An array record's excitation keys pointing at its samples, written into ``folder`` as a column
    file in m/s2 (17 digits: read back to the same bits)."""
    samples = os.path.join(folder, f"{scenario.name}.record.txt")
    np.savetxt(samples, scenario.record_samples(), fmt="%.17g")
    excitation = dict(excitation)
    excitation.update({"file": samples, "format": "column", "units": "m/s2", "dt": scenario.record_dt(), "scale": 1.0})
    excitation.pop("duration", None)  # the samples are already cut
    return excitation


def _scenario_file(scenario: Scenario | str | os.PathLike[str], folder: str) -> str:
    """A file the command can read for this scenario: its own file, else its resolved JSON (JSON is
    YAML) written into ``folder``, an array record beside it as a column file in m/s2."""
    if not isinstance(scenario, Scenario):
        return os.fspath(scenario)
    if scenario.path and not scenario.removals and not scenario.values:
        return scenario.path
    data = scenario.to_dict()
    if scenario.has_array_record:
        data["excitation"] = _samples_file(scenario, data["excitation"], folder)
    path = os.path.join(folder, f"{scenario.name}.scenario.yaml")
    with open(path, "w", encoding="utf-8") as file:
        json.dump(data, file, indent=1)
    return path


def _command(args: list[str]) -> int:
    return _slidelab.command([str(arg) for arg in args])


def compare(*scenarios: Scenario | str | os.PathLike[str], engines: Sequence[str] | None = None,
            reference: str | None = None, out: str | os.PathLike[str] | None = None, plots: bool = False):
    """Runs ``slidelab compare`` on one scenario (or two, overlaid) and returns its JSON report as a dict
    (a list of two dicts for two scenarios); docs/compare.md lists the keys.

    ``engines`` defaults to every known engine, ``reference`` to the scenario's compare.reference. The
    report's ``verdict`` is PASS, FAIL or NOT JUDGED (the command's exit 1 is a FAIL here, not an
    exception). Files go to ``out`` when given (plots with ``plots=True``), else to a temporary folder.
    """
    if not 1 <= len(scenarios) <= 2:
        raise InputError(f"compare: give one or two scenarios (got {len(scenarios)})")
    loaded = [_as_scenario(s) for s in scenarios]
    with tempfile.TemporaryDirectory(prefix="slidelab-compare-") as temporary:
        folder = os.fspath(out) if out is not None else temporary
        args = ["compare", *[_scenario_file(s, temporary) for s in loaded], "--out", folder]
        if engines is not None:
            args += ["--engines", ",".join(engines)]
        if reference is not None:
            args += ["--reference", reference]
        if not plots:
            args.append("--no-plots")
        _command(args)
        reports = []
        for s in loaded:
            with open(os.path.join(folder, f"{s.name}.compare.json"), encoding="utf-8") as file:
                reports.append(json.load(file))
    return reports[0] if len(reports) == 1 else reports


def validate(scenarios: Scenario | str | os.PathLike[str] | Sequence[Scenario | str | os.PathLike[str]],
             labs: str | os.PathLike[str] | Sequence[str | os.PathLike[str]], engines: Sequence[str] | None = None,
             out: str | os.PathLike[str] | None = None, band_pass: tuple[float, float] | None = None,
             max_lag: float | None = None, max_nrmse: float | None = None, calibrate: Sequence[str] | None = None,
             plots: bool = False, name: str | None = None) -> dict[str, Any]:
    """Runs ``slidelab validate`` (scenarios against lab recordings, optionally calibrating the keys in
    ``calibrate``) and returns validation.json as a dict (docs/lab-data.md lists the keys)."""
    scenario_list = list(scenarios) if isinstance(scenarios, (list, tuple)) else [scenarios]
    lab_list = list(labs) if isinstance(labs, (list, tuple)) else [labs]
    loaded = [_as_scenario(s) for s in scenario_list]
    with tempfile.TemporaryDirectory(prefix="slidelab-validate-") as temporary:
        folder = os.fspath(out) if out is not None else temporary
        args = ["validate", *[_scenario_file(s, temporary) for s in loaded], "--out", folder]
        for lab in lab_list:
            args += ["--lab", os.fspath(lab)]
        if engines is not None:
            args += ["--engines", ",".join(engines)]
        if band_pass is not None:
            args += ["--band-pass", f"{band_pass[0]!r},{band_pass[1]!r}"]
        if max_lag is not None:
            args += ["--max-lag", repr(float(max_lag))]
        if max_nrmse is not None:
            args += ["--max-nrmse", repr(float(max_nrmse))]
        if calibrate:
            args += ["--calibrate", ",".join(calibrate)]
        if not plots:
            args.append("--no-plot")
        if name:
            args += ["--name", name]
        _command(args)
        with open(os.path.join(folder, (f"{name}." if name else "") + "validation.json"), encoding="utf-8") as file:
            return json.load(file)


def render(inputs: Result | Scenario | str | os.PathLike[str] | Sequence[Result | Scenario | str | os.PathLike[str]],
           path: str | os.PathLike[str], engines: Sequence[str] | None = None, still: float | None = None,
           size: tuple[int, int] | None = None, fps: float | None = None, exaggerate: float | None = None,
           msaa: int | None = None, start: float | None = None, end: float | None = None,
           slow_motion: float | None = None) -> str:
    """Renders runs side by side off-screen (``slidelab render``) to ``path``: an MP4, or with ``still``
    the PNG of the frame at that time (s). Inputs are Results (written first), scenarios (run with
    ``engines``, default coupled) or run JSON paths. Returns the path written; docs/render.md."""
    items = list(inputs) if isinstance(inputs, (list, tuple, Results)) else [inputs]
    target = os.path.abspath(os.fspath(path))
    os.makedirs(os.path.dirname(target), exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".slidelab-render-", dir=os.path.dirname(target)) as temporary:
        files = []
        for item in items:
            if isinstance(item, Result):
                run_json = item.write(os.path.join(temporary, "runs"))[1]
                if item.scenario.has_array_record:
                    # The run JSON names the array as its record file: point it at the samples.
                    with open(run_json, encoding="utf-8") as file:
                        written = json.load(file)
                    written["scenario"]["excitation"] = _samples_file(item.scenario, written["scenario"]["excitation"],
                                                                      temporary)
                    with open(run_json, "w", encoding="utf-8") as file:
                        json.dump(written, file, indent=2)
                files.append(run_json)
            else:
                files.append(_scenario_file(item, temporary))
        drawn = os.path.join(temporary, "out")
        args = ["render", *files, "--out", drawn]
        options = {"--engines": ",".join(engines) if engines else None, "--still": still,
                   "--size": f"{size[0]}x{size[1]}" if size else None, "--fps": fps, "--exaggerate": exaggerate,
                   "--msaa": msaa, "--from": start, "--to": end, "--slow-motion": slow_motion}
        for flag, value in options.items():
            if value is not None:
                args += [flag, repr(value) if isinstance(value, float) else str(value)]
        _command(args)
        written = [name for name in os.listdir(drawn) if name.endswith(".png" if still is not None else ".mp4")]
        if len(written) != 1:
            raise RunError(f"render: expected one output in {drawn}, found {written}")
        shutil.move(os.path.join(drawn, written[0]), target)
    return target
