"""compare, validate and render from Python: the command's reports as dicts, its files."""
import filecmp
import json

import numpy as np
import pytest

import slidelab
from conftest import cli, json_without_wall_times

STICK_SLIP = "scenarios/agreement/rigid_stick_slip.yaml"
FREE = "scenarios/botero_romo_free.yaml"


def same_report(a, b, folders):
    """Two reports equal but for wall times and the output folders named in them."""
    text_a, text_b = json.dumps(a), json.dumps(b)
    for folder in folders:
        text_a, text_b = text_a.replace(str(folder), "OUT"), text_b.replace(str(folder), "OUT")
    return json.loads(text_a) == json.loads(text_b)


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k != "wall_time_s"}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def test_compare_returns_the_commands_json_report(tmp_path):
    code, _, err = cli("compare", STICK_SLIP, "--engines", "coupled,decoupled,newmark", "--no-plots", "--out", tmp_path / "cli")
    assert code == 0, err
    report = slidelab.compare(STICK_SLIP, engines=["coupled", "decoupled", "newmark"], out=tmp_path / "python")
    written = json_without_wall_times(tmp_path / "cli" / f"{slidelab.load(STICK_SLIP).name}.compare.json")
    assert same_report(strip(report), written, [tmp_path / "cli", tmp_path / "python"])
    assert report["verdict"] in ("PASS", "NOT JUDGED")
    # Without out, the report is returned and its files are gone with the temporary folder.
    again = slidelab.compare(slidelab.load(STICK_SLIP), engines=["coupled", "newmark"])
    assert again["reference"] == "coupled" and [e["engine"] for e in again["engines"]][:2] == ["coupled", "newmark"]


def test_compare_of_a_scenario_with_overrides_runs_the_overridden_scenario():
    heavier = slidelab.load(STICK_SLIP, set={"interface.friction.static": 0.5, "interface.friction.kinetic": 0.5})
    plain = slidelab.compare(STICK_SLIP, engines=["coupled"])
    changed = slidelab.compare(heavier, engines=["coupled"])
    # More friction: less sliding (m), as the runs themselves say.
    expected = slidelab.run(heavier, ["coupled"])[0].summary["sliding_peak_to_peak"]
    assert changed["engines"][0]["sliding_peak_to_peak_m"] == expected  # the same run, the same bits
    assert changed["engines"][0]["sliding_peak_to_peak_m"] < plain["engines"][0]["sliding_peak_to_peak_m"]


def test_compare_of_bad_input_raises_input_error():
    with pytest.raises(slidelab.InputError, match="nosuch"):
        slidelab.compare(STICK_SLIP, engines=["nosuch"])


def test_validate_returns_the_commands_validation_json(tmp_path):
    args = ["--lab", "data/examples/free_lab.csv", "--engines", "coupled", "--no-plot"]
    code, _, err = cli("validate", FREE, *args, "--out", tmp_path / "cli")
    assert code == 0, err
    report = slidelab.validate(FREE, "data/examples/free_lab.csv", engines=["coupled"], out=tmp_path / "python")
    written = json_without_wall_times(tmp_path / "cli" / "validation.json")
    assert same_report(strip(report), written, [tmp_path / "cli", tmp_path / "python"])


def test_validate_with_calibration_returns_a_verdict_that_is_not_converged(tmp_path):
    # The README's calibration without bounds on the damping ratio: its default range (0.02 +- 50 %)
    # ends at the truth, 0.03, so the command exits 1 with "on a bound"; Python returns the report.
    report = slidelab.validate(FREE, "data/examples/free_lab.csv", engines=["coupled"], out=tmp_path,
                               calibrate=["interface.friction.static", "interface.friction.kinetic",
                                          "body.damping.ratio"])
    calibration = report["calibration"]
    assert calibration["verdict"] == "on a bound"
    assert not calibration["converged"]
    assert calibration["parameters"][2]["on_bound"]


def test_render_writes_the_commands_still(tmp_path):
    results = slidelab.run(FREE, ["coupled"])
    png = slidelab.render(results[0], tmp_path / "still.png", still=10.3, size=(320, 180), msaa=1)
    assert png == str(tmp_path / "still.png")
    code, _, err = cli("run", FREE, "--engines", "coupled", "--out", tmp_path / "runs")
    assert code == 0, err
    code, _, err = cli("render", tmp_path / "runs" / "botero_romo_free.coupled.json", "--still", "10.3",
                       "--size", "320x180", "--msaa", "1", "--out", tmp_path / "cli")
    assert code == 0, err
    # The same frame, pixel for pixel (the same drawing of the same run).
    assert filecmp.cmp(png, tmp_path / "cli" / "botero_romo_free.coupled.t10.3.png", shallow=False)


def test_render_of_a_bad_window_raises_input_error(tmp_path):
    result = slidelab.run(STICK_SLIP, ["newmark"])[0]
    with pytest.raises(slidelab.InputError, match="--still 1000000: the time must lie in the window shown"):
        slidelab.render(result, tmp_path / "x.png", still=1e6)


def test_compare_of_an_array_record_scenario_is_that_of_its_file():
    # The in-memory record is handed to the command as a column file of its samples in m/s2, read
    # back to the same bits: the same metrics as the file scenario, to the last digit.
    petrolia = "scenarios/agreement/recorded_motion_petrolia.yaml"
    data = slidelab.load(petrolia).to_dict()
    data["excitation"] = {"kind": "record", "acceleration": np.loadtxt("data/records/CapeMendocino1992_PET-000"),
                          "dt": 0.02, "duration": 21.0, "tail": 1.0}
    from_array = slidelab.compare(slidelab.Scenario.from_dict(data), engines=["coupled", "newmark"])
    from_file = slidelab.compare(petrolia, engines=["coupled", "newmark"])
    for a, b in zip(from_array["engines"], from_file["engines"]):
        a, b = strip(a), strip(b)
        for key in ("csv", "json"):
            a.pop(key), b.pop(key)
        assert a == b
    assert from_array["verdict"] == from_file["verdict"]
