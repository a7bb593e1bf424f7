"""Type stub of `import slidelab` (docs/python.md): what an editor completes and documents."""
from __future__ import annotations

import os
from typing import Any, Iterable, Mapping, Sequence, overload

import numpy as np
import numpy.typing as npt
import pandas as pd

__version__: str
DEFAULT_ENGINES: tuple[str, ...]

_Path = str | os.PathLike[str]


class InputError(ValueError):
    """Bad input (exit 2): the message names the file and line (or the dict), the key, the rule and the value."""


class UnsupportedError(RuntimeError):
    """An engine cannot run the scenario, or was not compiled in (exit 3); the message says why."""


class RunError(RuntimeError):
    """A run failed: a NaN or a runaway state (exit 4); the message names the time and the state."""


class Scenario:
    """A validated scenario (docs/scenario.md): from slidelab.load or Scenario.from_dict."""

    @property
    def name(self) -> str:
        """The outputs' name."""
    @property
    def description(self) -> str: ...
    @property
    def source_file(self) -> str:
        """The file (or 'dict') it was read from, as messages name it."""
    @property
    def path(self) -> str:
        """The scenario file; '' when it did not come from a file."""
    @property
    def removals(self) -> list[str]:
        """The key paths `unset` removed."""
    @property
    def values(self) -> list[str]:
        """The `set` overrides, as key=value texts."""
    @property
    def has_array_record(self) -> bool:
        """True when the record was given as an array (no file)."""
    @classmethod
    def from_dict(cls, data: Mapping[str, Any], base_dir: _Path | None = None, source_name: str = "dict") -> Scenario:
        """A scenario from a dict keyed as the file is; an excitation {kind: record, acceleration: array, dt, units,
        scale, duration, tail} needs no file. Raises InputError naming the key path, rule and value."""
    def to_dict(self) -> dict[str, Any]:
        """The resolved scenario, as a run JSON's 'scenario' holds it; from_dict reads it back to the same bits."""
    def to_json(self) -> str:
        """to_dict() as JSON text."""
    def modes(self) -> dict[str, Any]:
        """The fixed-base modes, as `slidelab modes --json` prints them."""
    def modes_json(self) -> str: ...
    def with_record(self, acceleration: npt.ArrayLike, dt: float, units: str = "g", scale: float = 1.0,
                    duration: float = 0.0, tail: float = 0.0, name: str = "array") -> Scenario:
        """This scenario with its excitation replaced by the samples (in units g, m/s2 or gal, one every dt s),
        converted as a record file's are; duration (s, 0: whole) cuts it, tail (s) of rest after it."""
    def record_samples(self) -> npt.NDArray[np.float64]:
        """A copy of the record's samples as run (m/s2, scaled); empty for a sine or a pulse."""
    def record_dt(self) -> float:
        """s, the record's time step (0 without a record)."""


class Result:
    """One engine's run of a scenario: channels (docs/outputs.md), events, summary."""

    @property
    def engine(self) -> str: ...
    @property
    def scenario(self) -> Scenario:
        """The resolved scenario that was run."""
    @property
    def rows(self) -> int: ...
    @property
    def channel_names(self) -> list[str]:
        """The channels in CSV order (time first)."""
    @property
    def units(self) -> dict[str, str]: ...
    @property
    def wall_time_s(self) -> float:
        """s, the engine's own run."""
    @property
    def channels(self) -> dict[str, npt.NDArray[np.float64]]:
        """Every channel as a read-only view on the Result's storage (no copy)."""
    @property
    def events(self) -> list[dict[str, Any]]:
        """The stick/slip events: time (s), kind (slip_start, slip_end), direction."""
    @property
    def summary(self) -> dict[str, Any]:
        """The run JSON's summary keys (docs/outputs.md)."""
    def channel(self, name: str) -> npt.NDArray[np.float64]:
        """A channel as a read-only numpy view whose base is this Result; KeyError naming the channels when unknown."""
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by time (s) with the CSV's other columns (a copy)."""
    def to_json(self) -> dict[str, Any]:
        """The whole run JSON `slidelab run` writes."""
    def run_json(self) -> str: ...
    def summary_json(self) -> str: ...
    def event_tuples(self) -> list[tuple[float, str, int]]: ...
    def write(self, out_dir: _Path) -> tuple[str, str]:
        """Writes DIR/<name>.<engine>.csv and .json, the bytes `slidelab run` writes; returns their paths."""


class Results(list[Result]):
    """The Results of one run call, in the engines' order."""

    @overload
    def __getitem__(self, key: str) -> Result: ...
    @overload
    def __getitem__(self, key: int) -> Result: ...


def engines() -> list[str]:
    """Every engine this build knows, compiled in or not."""
def compiled_engines() -> list[str]:
    """The engines this build can run."""
def load(path: _Path, set: Mapping[str, Any] | None = None, unset: Iterable[str] | None = None) -> Scenario:
    """Loads a scenario file as `slidelab run PATH --unset K --set K=V` does; InputError on bad input."""
def run(scenario: Scenario | _Path, engines: Sequence[str] = ...) -> Results:
    """Runs the scenario through each engine (GIL released); UnsupportedError or RunError at the first that cannot."""
def batch(cases: Iterable[Mapping[str, Any]], scenario: Scenario | _Path | None = None, threads: int = 0) -> pd.DataFrame:
    """Runs manifest-like cases (records as files, stochastic specs or arrays) as `slidelab batch` does; results.csv's
    columns, rows in the cases' order."""
@overload
def compare(scenario: Scenario | _Path, /, *, engines: Sequence[str] | None = None, reference: str | None = None,
            out: _Path | None = None, plots: bool = False) -> dict[str, Any]:
    """`slidelab compare` of one scenario: its JSON report as a dict."""
@overload
def compare(scenario: Scenario | _Path, other: Scenario | _Path, /, *, engines: Sequence[str] | None = None,
            reference: str | None = None, out: _Path | None = None, plots: bool = False) -> list[dict[str, Any]]:
    """`slidelab compare` of two scenarios (overlaid): their two reports."""
def validate(scenarios: Scenario | _Path | Sequence[Scenario | _Path], labs: _Path | Sequence[_Path],
             engines: Sequence[str] | None = None, out: _Path | None = None, band_pass: tuple[float, float] | None = None,
             max_lag: float | None = None, max_nrmse: float | None = None, calibrate: Sequence[str] | None = None,
             plots: bool = False, name: str | None = None) -> dict[str, Any]:
    """`slidelab validate` against lab recordings (and calibration): validation.json as a dict."""
def render(inputs: Result | Scenario | _Path | Sequence[Result | Scenario | _Path], path: _Path,
           engines: Sequence[str] | None = None, still: float | None = None, size: tuple[int, int] | None = None,
           fps: float | None = None, exaggerate: float | None = None, msaa: int | None = None,
           start: float | None = None, end: float | None = None, slow_motion: float | None = None) -> str:
    """`slidelab render` to path: an MP4, or with still=T the PNG of the frame at T s. Returns the path."""
