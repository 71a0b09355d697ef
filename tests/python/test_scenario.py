"""stickslip.Scenario: the loader's checks, dict round trips, docstrings."""
import pytest

import stickslip


def test_load_and_properties(nominal):
    assert nominal.name == "nominal" and nominal.duration_s == 60
    assert nominal.controllers == ["pid", "smc", "tf-smc", "tf-smc-pid"]
    assert nominal.dt_s == 1 / 300 and nominal.plant == {"model": "two-mass"}
    assert "nominal" in repr(nominal)


def test_to_dict_round_trip(nominal):
    d = nominal.to_dict()
    assert isinstance(d["controllers"], dict)  # the gain-set file's gains written inline
    again = stickslip.Scenario.from_dict(d)
    assert again.to_dict() == d
    assert stickslip.simulate(again, ["pid"])["pid"].metrics == stickslip.simulate(nominal, ["pid"])["pid"].metrics


def test_bad_input_names_file_and_json_path(source_dir, tmp_path):
    with pytest.raises(stickslip.InputError, match="nope.json: cannot open"):
        stickslip.Scenario.load(tmp_path / "nope.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "b", "drive": {"omega_rf": 9}}')
    with pytest.raises(ValueError, match=r"bad.json: \$.drive.omega_rf: unknown key 'omega_rf'; did you mean 'omega_ref'\?"):
        stickslip.Scenario.load(bad)
    with pytest.raises(stickslip.InputError, match=r"<dict>: \$.drive.omega_ref: -1 is out of range"):
        stickslip.Scenario.from_dict({"name": "t", "drive": {"omega_ref": -1}, "controllers": {}})
    with pytest.raises(TypeError, match=r"\$.drive.omega_ref: object has no JSON form"):
        stickslip.Scenario.from_dict({"name": "t", "drive": {"omega_ref": object()}})


def test_from_dict_resolves_relative_paths_against_base_dir(source_dir):
    d = {"name": "t", "drive": {"omega_ref": 9.32}, "controllers": "gains/joint.json"}
    with pytest.raises(stickslip.InputError, match="no gain-set file"):
        stickslip.Scenario.from_dict(d)
    assert stickslip.Scenario.from_dict(d, base_dir=source_dir / "scenarios").controllers == [
        "pid", "smc", "tf-smc", "tf-smc-pid"]


def test_help_is_useful():
    for f in (stickslip.simulate, stickslip.map, stickslip.frame, stickslip.video, stickslip.report,
              stickslip.modes, stickslip.Scenario.load, stickslip.Simulation):
        assert f.__doc__ and len(f.__doc__) > 60, f
    assert "sample_rate_hz" in stickslip.__doc__ and "Measurement" in stickslip.simulate.__doc__
    assert "omega_b_hat" in stickslip.Measurement.omega_b_hat.__doc__ or "observer" in stickslip.Measurement.omega_b_hat.__doc__
