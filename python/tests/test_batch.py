"""The batch from Python: the same cases as `slidelab batch`, records as files or arrays in memory,
the same rows as its results.csv."""
import csv
import os

import numpy as np
import pytest

import slidelab
from conftest import cli

MANIFEST = "data/examples/manifest.csv"
SLOPE = "data/examples/slope.yaml"
COMPARED = ["id", "engine", "polarity", "ky_g", "permanent_sliding_m", "max_sliding_m", "pga_g", "pgv_m_s", "arias_m_s",
            "d5_95_s", "ky_kmax", "status", "message"]  # every column but the record's text and the wall time


def cell(value):
    """A value as results.csv prints it (cli/batch/batch_results.cc: %.9g, empty when absent)."""
    if isinstance(value, float):
        return "" if np.isnan(value) else "%.9g" % value
    return str(value)


def manifest_cases(records_as_arrays):
    cases = []
    with open(MANIFEST, newline="") as file:
        for row in csv.DictReader(file):
            case = {k: v for k, v in row.items() if v != ""}
            if not case["record"].startswith("stochastic:"):
                path = os.path.join(os.path.dirname(MANIFEST), case["record"])
                case["record"] = np.loadtxt(path) if records_as_arrays else path
            cases.append(case)
    return cases


def cli_rows(tmp_path):
    code, _, err = cli("batch", MANIFEST, "--scenario", SLOPE, "--out", tmp_path, "--no-progress")
    assert code == 0, err
    with open(tmp_path / "results.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    return {(r["id"], r["polarity"]): r for r in rows}


@pytest.mark.parametrize("records_as_arrays", [False, True])
def test_a_batch_from_python_is_the_commands_batch(records_as_arrays, tmp_path):
    expected = cli_rows(tmp_path)
    frame = slidelab.batch(manifest_cases(records_as_arrays), scenario=SLOPE)
    assert list(frame.columns) == open(tmp_path / "results.csv").readline().strip().split(",")
    assert len(frame) == len(expected) == 8  # 5 rows, three of them both polarities
    for _, row in frame.iterrows():
        written = expected[(row["id"], row["polarity"])]
        for column in COMPARED:
            assert cell(row[column]) == written[column], (row["id"], column)
        assert row["status"] == "ok"


def test_a_sweep_of_the_flexible_body_is_a_few_lines():
    record = np.loadtxt("data/records/Northridge1994_RRS-228")
    cases = [{"id": f"m{mass}-mu{mu}", "record": record, "dt": 0.01, "name": "RRS-228", "engine": "coupled",
              "set": {"body.plates.2.mass": mass, "interface.friction.static": mu, "interface.friction.kinetic": mu}}
             for mass in (2.0, 4.44, 8.0) for mu in (0.2, 0.3)]
    base = slidelab.load("scenarios/botero_romo_free.yaml", set={"simulation.output_dt": 0.01})
    frame = slidelab.batch(cases, scenario=base)
    assert list(frame["id"]) == [case["id"] for case in cases]
    assert set(frame["status"]) == {"ok"} and set(frame["record"]) == {"RRS-228"}
    # Each row is the engine's run of that body: rerun each case directly and compare its sliding (m)
    # to the 9 digits the row carries.
    rows = frame.set_index("id")
    for mass in (2.0, 4.44, 8.0):
        for mu in (0.2, 0.3):
            one = base.to_dict()
            one["body"]["plates"][2]["mass"] = mass
            one["interface"]["friction"] = {"static": mu, "kinetic": mu}
            one["excitation"] = {"kind": "record", "acceleration": record, "dt": 0.01, "tail": 2.0}
            direct = slidelab.run(slidelab.Scenario.from_dict(one), ["coupled"])[0].summary
            row = rows.loc[f"m{mass}-mu{mu}"]
            assert "%.9g" % row["permanent_sliding_m"] == "%.9g" % direct["permanent_sliding"]
            assert "%.9g" % row["max_sliding_m"] == "%.9g" % direct["max_abs_sliding"]


def test_a_bad_case_names_its_index_column_and_value_and_nothing_runs():
    cases = [{"id": "good", "record": "stochastic:seed=1,pga=0.2,duration=5", "ky_g": 0.1},
             {"id": "bad", "record": np.zeros(10), "dt": -1, "ky_g": 0.1}]
    with pytest.raises(slidelab.InputError, match=r"cases\[1\].*dt.*-1"):
        slidelab.batch(cases)
    with pytest.raises(slidelab.InputError, match=r"cases\[0\]: unknown column"):
        slidelab.batch([{"id": "x", "recrod": "a"}])
