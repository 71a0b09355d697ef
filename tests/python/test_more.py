"""stickslip.map, modes, frame, video and the co-simulation API."""
import json
import subprocess

import numpy as np
import pytest

import stickslip


def test_modes_is_modes_json(cli, source_dir):
    path = source_dir / "scenarios" / "string-nominal.json"
    printed = json.loads(subprocess.run([str(cli), "modes", str(path), "--json"], check=True, capture_output=True,
                                        text=True).stdout)
    assert stickslip.modes(path) == printed


def test_map_is_map_csv(cli, source_dir, tmp_path):
    spec = source_dir / "tests" / "map" / "fixtures" / "small.json"
    subprocess.run([str(cli), "map", str(spec), "--out", str(tmp_path / "m")], check=True, capture_output=True)
    import pandas as pd

    written = pd.read_csv(tmp_path / "m" / "map.csv", float_precision="round_trip")
    df = stickslip.map(spec, jobs=2)
    pd.testing.assert_frame_equal(df, written)
    pd.testing.assert_frame_equal(stickslip.map(spec, threads=1), written)  # the former name of jobs
    envelope = json.loads((tmp_path / "m" / "map.json").read_text())["envelope"]
    assert df.attrs["envelope"] == envelope


def test_map_with_a_python_controller(source_dir, discrete_pi):
    spec = source_dir / "tests" / "map" / "fixtures" / "small.json"
    df = stickslip.map(spec, {"mine": discrete_pi()})
    assert list(df.controller.unique()) == ["pid", "smc", "tf-smc", "tf-smc-pid", "mine"]
    mine = df[df.controller == "mine"]
    pid = stickslip.map(spec, {"pid": {"K_p": 637, "K_i": 1880, "K_d": 0}})
    assert len(mine) == 12 and len(pid) == 48


def test_map_from_a_dict(source_dir):
    d = {"scenario": "short.json", "controllers": ["pid"],
         "axes": [{"key": "drive.omega_ref", "from": 6, "to": 10, "count": 3}]}
    df = stickslip.map(d, base_dir=source_dir / "tests" / "map" / "fixtures")
    assert list(df["drive.omega_ref"]) == [6, 8, 10]
    with pytest.raises(stickslip.InputError, match=r"<map>.json: \$.axes\[0\]"):
        stickslip.map({**d, "axes": [{"key": "drive.omega_rf", "from": 1, "to": 2, "count": 2}]},
                      base_dir=source_dir / "tests" / "map" / "fixtures")


ENSEMBLE = {"scenario": "short.json", "controllers": ["pid", "tf-smc"],
            "axes": [{"key": "drive.omega_ref", "from": 4, "to": 9, "count": 3}],
            "uncertainty": {"samples": 4, "seed": 5,
                            "parameters": {"plant.J_b": {"dist": "uniform", "low": 337, "high": 411}}}}
ENSEMBLE_COLUMNS = ["samples", "stick_slip", "p_stick_slip", "p_low", "p_high", "torsional_oscillation",
                    "p_torsional_oscillation", "robust"]


def test_map_under_an_uncertain_plant_has_the_sample_columns(cli, source_dir, tmp_path):
    fixtures = source_dir / "tests" / "map" / "fixtures"
    (tmp_path / "e.json").write_text(json.dumps({**ENSEMBLE, "scenario": str(fixtures / "short.json")}))
    subprocess.run([str(cli), "map", str(tmp_path / "e.json"), "--out", str(tmp_path / "m")], check=True,
                   capture_output=True)
    written = json.loads((tmp_path / "m" / "map.json").read_text())
    df = stickslip.map(ENSEMBLE, base_dir=fixtures)
    assert len(df) == 6
    for _, row in df.iterrows():
        cell = next(c for c in written["cells"] if c["drive.omega_ref"] == row["drive.omega_ref"])
        expected = cell["results"][row["controller"]]
        for name in ENSEMBLE_COLUMNS:
            assert row[name] == expected[name], (name, row["controller"], row["drive.omega_ref"])
    assert (df["samples"] == 4).all()
    assert (df["p_low"] <= df["p_stick_slip"]).all() and (df["p_stick_slip"] <= df["p_high"]).all()


def test_map_columns_without_pandas_are_numpy_arrays(source_dir, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    out = stickslip.map(ENSEMBLE, base_dir=source_dir / "tests" / "map" / "fixtures")
    cells = out["cells"]
    assert cells["samples"].dtype == np.int64 and list(cells["samples"]) == [4] * 6
    assert cells["stick_slip"].dtype == np.int64
    assert cells["robust"].dtype == bool and not cells["robust"].any()  # 4 samples never make it robust
    assert cells["sample_error"].dtype.kind == "U"  # text, not a number
    assert np.array_equal(cells["p_stick_slip"], cells["stick_slip"] / cells["samples"])
    assert (cells["p_low"] <= cells["p_stick_slip"]).all() and (cells["p_high"] >= cells["p_stick_slip"]).all()


def test_frame_is_the_cli_frame(cli, source_dir, tmp_path, nominal):
    png = tmp_path / "f.png"
    subprocess.run([str(cli), "frame", str(source_dir / "scenarios" / "nominal.json"), "--time", "12.5", "--size",
                    "640x360", "--out", str(png)], check=True, capture_output=True)
    import matplotlib.image

    written = np.round(matplotlib.image.imread(png)[:, :, :3] * 255).astype(np.uint8)
    image = stickslip.frame(nominal, 12.5, size=(640, 360))
    assert image.shape == (360, 640, 3) and image.dtype == np.uint8
    assert np.array_equal(image, written)


def test_frame_and_video_with_a_python_controller(nominal, discrete_pi, tmp_path):
    image = stickslip.frame(nominal, 30, controllers={"mine": discrete_pi(), "pid": None}, size=(640, 360))
    assert image.std() > 10
    single = stickslip.frame(nominal, 30, controllers={"mine": discrete_pi()}, size=(640, 360))
    assert not np.array_equal(single, image)
    path = stickslip.video(nominal, tmp_path / "v.mp4", controllers={"mine": discrete_pi()}, size=(320, 180),
                           fps=10, speed=10, preset="ultrafast")
    assert path.stat().st_size > 10000
    with pytest.raises(stickslip.InputError, match=r"size=\(100, 101\)"):
        stickslip.frame(nominal, 1, size=(100, 101))
    with pytest.raises(stickslip.InputError, match="size=.99999, 99999"):
        stickslip.frame(nominal, 1, size=(99999, 99999))  # refused before anything is allocated
    with pytest.raises(stickslip.InputError, match="time=99"):
        stickslip.frame(nominal, 99)


def test_simulation_steps_the_plant(nominal, discrete_pi):
    sim = stickslip.Simulation(nominal, sample_rate_hz=100)
    law = discrete_pi()
    m = sim.measurement
    assert m.t_s == 0 and sim.time == 0
    while sim.time < 60 - 1e-9:
        m = sim.step(law(m))
    inside = stickslip.simulate(nominal, {"pi": discrete_pi()})["pi"]
    assert sim.time == 60 and sim.state["omega_b"] == inside.trace["omega_b"][-1]
    assert set(sim.state) == {"omega_r", "omega_b", "twist", "phi_r", "phi_b", "T_t", "stuck"}
    assert sim.design.J_b == 374
    with pytest.raises(stickslip.InputError, match="sample_rate_hz = 70 Hz"):
        stickslip.Simulation(nominal, sample_rate_hz=70)
    with pytest.raises(stickslip.InputError, match="must be finite"):
        sim.step(float("nan"))


def test_simulation_reports_divergence(nominal):
    sim = stickslip.Simulation(nominal, sample_rate_hz=100)
    with pytest.raises(stickslip.SimulationError, match="diverged") as e:
        for _ in range(6000):
            sim.step(5.0e8)
    assert e.value.time_s > 0


def test_map_with_failing_cells_keeps_every_other_cell(source_dir, discrete_pi):
    class Flaky(discrete_pi):  # raises from t = 1 s in the cells at 8 rad/s only
        def __call__(self, m):
            if m.t_s >= 1.0 and abs(m.omega_ref - 8.0) < 0.01:
                raise ValueError("flaky at 8 rad/s")
            return super().__call__(m)

    spec = {"scenario": "short.json", "controllers": ["pid"],
            "axes": [{"key": "drive.omega_ref", "from": 6, "to": 10, "count": 3}]}
    base = source_dir / "tests" / "map" / "fixtures"
    with pytest.warns(RuntimeWarning, match="1 of 6 map runs failed"):
        df = stickslip.map(spec, {"mine": Flaky()}, base_dir=base)
    clean = stickslip.map(spec, {"mine": discrete_pi()}, base_dir=base)
    failed = df[df.failed_at_s.notna()]
    assert list(failed.controller) == ["mine"] and list(failed["drive.omega_ref"]) == [8]
    assert failed.failed_at_s.iloc[0] == 1.0 and np.isnan(failed.ssi.iloc[0])
    assert "raised ValueError: flaky at 8 rad/s at t = 1.0000 s" in failed.error.iloc[0]
    import pandas as pd

    kept = df.failed_at_s.isna()
    pd.testing.assert_frame_equal(df[kept], clean[kept], check_dtype=False, check_exact=True)  # a failed row makes a column float
    assert df.attrs["envelope"]["mine"]["failed_runs"] == 1


def test_ctrl_c_in_a_python_law_stops_the_map(source_dir, discrete_pi):
    class Stops(discrete_pi):
        def __call__(self, m):
            if m.t_s >= 1.0:
                raise KeyboardInterrupt
            return super().__call__(m)

    spec = {"scenario": "short.json", "controllers": ["pid"],
            "axes": [{"key": "drive.omega_ref", "from": 6, "to": 10, "count": 3}]}
    with pytest.raises(KeyboardInterrupt):
        stickslip.map(spec, {"mine": Stops()}, base_dir=source_dir / "tests" / "map" / "fixtures")


def test_unit_slips_are_python_warnings(discrete_pi):
    d = {"name": "u", "duration_s": 5, "drive": {"omega_ref": 89},
         "controllers": {"pid": {"K_p": 637, "K_i": 1880, "K_d": 0}}}
    with pytest.warns(UserWarning, match=r"89 rad/s is 850 rpm, beyond what rigs turn .*write \"rpm\": 89"):
        stickslip.Scenario.from_dict(d)

    class KiloNewtonMetres(discrete_pi):  # the law's torque in kN m, where N m is meant
        def __call__(self, m):
            return super().__call__(m) / 1000.0

    sc = stickslip.Scenario.from_dict({**d, "drive": {"omega_ref": 9.32}})
    with pytest.warns(UserWarning, match="under half the 12.2 kN m that frees a stuck bit"):
        stickslip.simulate(sc, controllers={"mine": KiloNewtonMetres()})
def test_metrics_dataframe_has_numeric_dtypes(source_dir):
    # describe() and arithmetic need numbers, not objects (issue 28); None becomes NaN.
    pd = pytest.importorskip("pandas")
    runs = stickslip.simulate(source_dir / "scenarios" / "nominal.json", ["pid", "tf-smc"])
    runs.update(stickslip.simulate(source_dir / "scenarios" / "open-loop.json"))  # settling_time_s is None there
    df = runs.metrics()
    assert list(df.index) == ["pid", "tf-smc", "open-loop"]
    assert df["suppressed"].dtype == bool and df["stick_events"].dtype == "int64"
    others = df.drop(columns=["suppressed", "stick_events"])
    assert all(t == "float64" for t in others.dtypes), others.dtypes
    assert pd.isna(df.loc["open-loop", "settling_time_s"])
    assert df.loc["pid", "ssi"] == runs["pid"].metrics["ssi"]
    assert "ssi" in df.describe().columns


def test_a_controller_class_instead_of_an_instance(nominal, discrete_pi):
    with pytest.raises(TypeError, match=r"controller 'mine': DiscretePi is a class; give an instance of it: "
                                        r"\{'mine': DiscretePi\(\)\}"):
        stickslip.simulate(nominal, {"mine": discrete_pi})


def test_simulation_gives_the_metrics_of_the_run(nominal, discrete_pi):
    # Stepped to the scenario's end with the law a run would call, the co-simulation's metrics
    # are the run's; only the last sample's torque differs (the run samples the law once more).
    sim = stickslip.Simulation(nominal, sample_rate_hz=100)
    law = discrete_pi()
    m = sim.measurement
    while sim.time < 60 - 1e-9:
        m = sim.step(law(m))
    got = sim.metrics()
    want = stickslip.simulate(nominal, {"pi": discrete_pi()})["pi"].metrics
    assert list(got) == list(want)
    for key in want:
        if key in ("torque_rms_Nm", "torque_max_Nm"):
            assert got[key] == pytest.approx(want[key], rel=1e-6), key
        else:
            assert got[key] == want[key], key
    short = stickslip.Simulation(nominal, sample_rate_hz=100)
    for _ in range(100):
        short.step(20000.0)
    assert short.metrics()["torque_max_Nm"] == 20000.0  # one second: the window is all of it
