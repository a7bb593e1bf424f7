"""Results from Python: channels as read-only views on the C++ storage, DataFrames, events, summary,
and the run files, byte for byte those of `slidelab run`."""
import filecmp
import gc
import json

import numpy as np
import pandas as pd
import pytest

import slidelab
from conftest import cli, json_without_wall_times, shipped_scenarios

FREE = "scenarios/botero_romo_free.yaml"
NATIVE = ["coupled", "decoupled", "newmark"]


@pytest.fixture(scope="module")
def free():
    return slidelab.run(FREE, ["coupled"])["coupled"]


def test_a_channel_is_a_read_only_view_whose_base_is_the_result(free):
    sliding = free["sliding_disp"]
    assert sliding.base is free  # no copy: the array views the Result's own column
    assert sliding.dtype == np.float64 and sliding.shape == (free.rows,)
    assert not sliding.flags.writeable and not sliding.flags.owndata
    with pytest.raises(ValueError, match="read-only"):
        sliding[0] = 1.0
    # Two views of one channel share the memory: the same C++ vector, not two copies.
    assert free.channel("sliding_disp").__array_interface__["data"][0] == sliding.__array_interface__["data"][0]


def test_a_view_keeps_its_result_alive():
    result = slidelab.run("scenarios/agreement/rigid_stick_slip.yaml", ["newmark"])[0]
    view = result["sliding_disp"]
    expected = view.copy()
    del result
    gc.collect()
    # Memory freed by a dead Result would be reused by the next runs; the Result lives on as the
    # view's base, so its values are still there.
    slidelab.run("scenarios/agreement/rigid_stick_slip.yaml", ["newmark", "decoupled", "coupled"])
    assert np.array_equal(view, expected)
    assert view.base.engine == "newmark"


def test_unknown_channel_is_a_key_error_naming_the_channels(free):
    with pytest.raises(KeyError, match="sliding_disp"):
        free["slidng_disp"]


def test_to_pandas_is_indexed_by_time_with_the_csv_columns(free, tmp_path):
    frame = free.to_pandas()
    csv_path, _ = free.write(tmp_path)
    header = open(csv_path).readline().strip().split(",")
    assert frame.index.name == header[0] == "time"
    assert list(frame.columns) == header[1:]
    # The CSV holds 10 significant digits: the DataFrame's values agree with it to that (relative
    # 5e-10 of each value, plus 1e-300 for zeros).
    written = pd.read_csv(csv_path, index_col=0)
    assert np.allclose(frame.to_numpy(), written.to_numpy(), rtol=5e-10, atol=1e-300)
    assert np.array_equal(frame["sliding_disp"].to_numpy(), free["sliding_disp"])


def test_events_summary_and_units_are_the_run_jsons(free, tmp_path):
    _, json_path = free.write(tmp_path)
    written = json.load(open(json_path))
    assert free.events == written["events"]
    assert len(free.events) == 2 * 88  # the README's 88 slip episodes, a start and an end each
    summary = free.summary
    for key, value in summary.items():
        assert written[key] == value, key
    assert set(summary) <= set(written)
    assert free.units == written["units"]
    assert summary["slip_episodes"] == 88


@pytest.mark.parametrize("scenario", shipped_scenarios())
def test_written_files_are_the_commands_byte_for_byte(scenario, tmp_path):
    by_cli, by_python = tmp_path / "cli", tmp_path / "python"
    code, _, err = cli("run", scenario, "--engines", ",".join(NATIVE), "--out", by_cli)
    assert code == 0, err
    for result in slidelab.run(scenario, NATIVE):
        csv_path, json_path = result.write(by_python)
        name = csv_path.split("/")[-1]
        # Same bits: every value of every row, as the CSV's 10 digits print them.
        assert filecmp.cmp(csv_path, by_cli / name, shallow=False), name
        # The JSON differs only in the wall times.
        assert json_without_wall_times(json_path) == json_without_wall_times(by_cli / (name[:-4] + ".json"))


def test_unsupported_and_failed_runs_raise_the_commands_errors(tmp_path):
    slope = "data/examples/slope.yaml"
    engine = "ode" if "ode" in slidelab.engines() else "bullet"
    with pytest.raises(slidelab.UnsupportedError) as caught:
        slidelab.run(slope, ["newmark", engine])
    assert isinstance(caught.value, RuntimeError)
    code, _, err = cli("run", slope, "--engines", engine, "--out", tmp_path)
    assert code == 3 and str(caught.value) in err

    # A block on a 60 degree incline with mu 0.1: gravity wins and the run stops as a runaway
    # (tests/engines/native/native_closed_form_test.cc).
    runaway = {"name": "runaway", "body": {"kind": "rigid", "base": {"mass": 1.0, "size": [0.5, 0.5, 0.5]}},
               "interface": {"condition": "free", "incline_deg": 60.0, "sliding": "two-way",
                             "friction": {"static": 0.1, "kinetic": 0.1}},
               "excitation": {"kind": "pulse", "amplitude": 0.0, "length": 1.0, "duration": 30.0},
               "simulation": {"output_dt": 0.01}}
    with pytest.raises(slidelab.RunError, match="runaway state") as failed:
        slidelab.run(slidelab.Scenario.from_dict(runaway), ["newmark"])
    path = tmp_path / "runaway.yaml"
    path.write_text(json.dumps(runaway))
    code, _, err = cli("run", path, "--engines", "newmark", "--out", tmp_path / "out")
    assert code == 4 and str(failed.value) in err
