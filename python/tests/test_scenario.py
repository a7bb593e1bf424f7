"""Scenarios from Python: the command's loading, overrides, rules and messages."""
import json

import numpy as np
import pytest

import slidelab
from conftest import cli

FREE = "scenarios/botero_romo_free.yaml"


def test_load_reads_the_file_and_applies_set_and_unset_as_the_command_does(tmp_path):
    scenario = slidelab.load(FREE, set={"interface.yield_acceleration_g": 0.1}, unset=["interface.friction"])
    # The run JSON's scenario is the command's resolved scenario: the same dict, key by key, from the
    # same overrides.
    cli("run", FREE, "--engines", "newmark", "--unset", "interface.friction",
        "--set", "interface.yield_acceleration_g=0.1", "--out", tmp_path, check_code=0)
    with open(tmp_path / "botero_romo_free.newmark.json") as file:
        written = json.load(file)["scenario"]
    assert scenario.to_dict() == written
    assert scenario.name == "botero_romo_free"
    assert scenario.path == FREE


def test_bad_input_raises_input_error_a_value_error_with_the_commands_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(FREE).read().replace("mass: 4.44, radius", "mass: -4.44, radius", 1)
    assert text != open(FREE).read()
    bad.write_text(text)
    with pytest.raises(slidelab.InputError) as caught:
        slidelab.load(bad)
    assert isinstance(caught.value, ValueError)
    code, _, err = cli("check", bad)
    assert code == 2
    # The same message, which names the file, its line, the key path, the rule and the value.
    assert str(caught.value) in err
    assert str(bad) in str(caught.value) and "mass" in str(caught.value) and "-4.44" in str(caught.value)


def test_a_malformed_override_is_the_commands_error():
    with pytest.raises(slidelab.InputError, match="--unset interface=1"):
        slidelab.load(FREE, unset=["interface=1"])
    with pytest.raises(slidelab.InputError, match="body.plates.9"):
        slidelab.load(FREE, set={"body.plates.9.mass": 4.0})


def test_from_dict_round_trips_the_resolved_scenario():
    scenario = slidelab.load(FREE)
    again = slidelab.Scenario.from_dict(scenario.to_dict())
    assert again.to_dict() == scenario.to_dict()
    # Same bits: the two run the same (exact equality of every channel).
    a, b = slidelab.run(scenario, ["coupled"])[0], slidelab.run(again, ["coupled"])[0]
    for name in a.channel_names:
        assert np.array_equal(a[name], b[name]), name


def test_from_dict_names_the_dict_and_the_key_path_of_a_bad_value():
    data = slidelab.load(FREE).to_dict()
    data["body"]["plates"][1]["mass"] = -2.0
    with pytest.raises(slidelab.InputError) as caught:
        slidelab.Scenario.from_dict(data)
    message = str(caught.value)
    assert message.startswith("dict"), message
    assert "body.plates.1.mass" in message and "-2" in message, message
    data = slidelab.load(FREE).to_dict()
    data["interface"]["frictoin"] = data["interface"].pop("friction")
    with pytest.raises(slidelab.InputError, match="frictoin"):
        slidelab.Scenario.from_dict(data)


def test_modes_are_the_commands_modes_json():
    _, out, _ = cli("modes", FREE, "--json", check_code=0)
    assert slidelab.load(FREE).modes() == json.loads(out)


def test_engines_are_the_registrys():
    _, out, _ = cli("engines", check_code=0)
    for name in slidelab.engines():
        assert name in out
    assert {"coupled", "decoupled", "newmark"} <= set(slidelab.compiled_engines())
