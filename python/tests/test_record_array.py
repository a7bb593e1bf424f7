"""Excitation from numpy: a record given as an array with dt and units, no file, run exactly as the
same samples read from a file."""
import numpy as np
import pytest

import slidelab

PETROLIA = "scenarios/agreement/recorded_motion_petrolia.yaml"
RECORD = "data/records/CapeMendocino1992_PET-000"


def array_twin(units="g", factor=1.0):
    """The Petrolia scenario with its record replaced by the file's samples as an array."""
    data = slidelab.load(PETROLIA).to_dict()
    data["excitation"] = {"kind": "record", "acceleration": np.loadtxt(RECORD) * factor, "dt": 0.02, "units": units,
                          "duration": 21.0, "tail": 1.0, "name": "PET-000 (numpy)"}
    return slidelab.Scenario.from_dict(data)


@pytest.mark.parametrize("units,factor", [("g", 1.0), ("gal", 980.665), ("m/s2", 9.80665)])
def test_an_array_record_runs_as_the_file_does(units, factor):
    from_file = slidelab.run(PETROLIA, ["newmark", "coupled"])
    from_array = slidelab.run(array_twin(units, factor), ["newmark", "coupled"])
    for a, b in zip(from_file, from_array):
        sliding_a, sliding_b = a["sliding_disp"], b["sliding_disp"]
        if units == "g":
            # The same numbers (numpy and the project's scanner both round correctly), the same
            # conversion: the same bits.
            assert np.array_equal(sliding_a, sliding_b)
            assert np.array_equal(a["table_acc"], b["table_acc"])
        else:
            # Another unit multiplies then divides by the factor: one rounding per sample, so agreement
            # to 1e-12 of the peak sliding (m), far below the CSV's 10 digits.
            assert np.max(np.abs(sliding_a - sliding_b)) <= 1e-12 * np.max(np.abs(sliding_a))
        assert a.summary["slip_episodes"] == b.summary["slip_episodes"] > 0


def test_with_record_replaces_the_excitation_of_a_loaded_scenario():
    samples = np.loadtxt(RECORD)
    scenario = slidelab.load(PETROLIA).with_record(samples, dt=0.02, duration=21.0, tail=1.0)
    excitation = scenario.to_dict()["excitation"]
    assert excitation["kind"] == "record" and excitation["dt"] == 0.02 and excitation["tail"] == 1.0
    # Cut at 21 s: 1051 samples of 0.02 s, in m/s2 (g = 9.80665 m/s2 exactly).
    assert scenario.record_samples().shape == (1051,)
    assert np.array_equal(scenario.record_samples(), samples[:1051] * 9.80665)


@pytest.mark.parametrize("change,message", [
    ({"dt": -0.01}, "excitation.dt: must be > 0 s"),
    ({"units": "furlongs"}, "excitation.units: must be one of g | m/s2 | gal"),
    ({"tail": -1.0}, "excitation.tail: must be >= 0 s"),
    ({"acceleration": np.array([0.1, np.nan, 0.2])}, "excitation.acceleration[1]: must be a finite number"),
    ({"acceleration": np.zeros((3, 2))}, "must be a 1-D array"),
    ({"acceleration": np.zeros(1)}, "at least 2 samples"),
    ({"file": "x"}, "unknown: file"),
])
def test_a_bad_array_record_names_the_key_rule_and_value(change, message):
    data = slidelab.load(PETROLIA).to_dict()
    data["excitation"] = {"kind": "record", "acceleration": np.zeros(100), "dt": 0.02, **change}
    with pytest.raises(slidelab.InputError, match=message.replace("[", r"\[").replace("|", r"\|")):
        slidelab.Scenario.from_dict(data)
