"""The library API of docs/python.md (issue 22): scenarios from a path, text or mapping and their
variations, the controller from a URDF with every trajectory type and designed gains, pandas
tables, sweeps, joint names, stubs and docstrings.

Run by ctest twice: on the build folder's package (python_tests) and on the package pip
installed into a fresh venv (python_venv_install, tests/python/venv_install_test.sh), from a
folder outside the source tree. PERA_SOURCE_DIR names the source tree (its configs).
"""
import ast
import math
import os
import pathlib
import shutil

import numpy as np
import pytest
import yaml

import pera

SOURCE = pathlib.Path(os.environ.get("PERA_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CONFIGS = SOURCE / "configs"
PERA_URDF = SOURCE / "assets" / "pera" / "pera.urdf"
PERA_JOINTS = ["shoulder_pitch", "shoulder_yaw", "elbow_pitch"]
SHORT = {"duration": 1.0, "metrics.settle_time": 0.5}
GAINS = dict(alpha=[11.0, 1.7, 6.0], beta=[40.0, 30.0, 30.0], K_c=[1.0, 2.0, 0.1],
             R_c=[0.4, 0.11, 0.5])


def same_run(a, b):
    """Two runs of the same deterministic code on the same input: equal to the bit."""
    assert list(a.trajectory) == list(b.trajectory)
    for name in a.trajectory:
        np.testing.assert_array_equal(a.trajectory[name], b.trajectory[name], err_msg=name)
    assert a.summary == b.summary


def test_load_scenario_takes_str_and_pathlike():
    path = CONFIGS / "paper_simulation.yaml"
    from_str = pera.load_scenario(str(path), SHORT)
    from_path = pera.load_scenario(path, SHORT)

    class Custom:  # any os.PathLike, not only pathlib's
        def __fspath__(self):
            return str(path)

    from_custom = pera.load_scenario(Custom(), SHORT)
    assert from_str.yaml == from_path.yaml == from_custom.yaml
    assert from_path.source == str(path)
    with pytest.raises(TypeError):
        pera.load_scenario(str(path).encode())
    with pytest.raises(ValueError, match="missing.yaml"):
        pera.load_scenario(CONFIGS / "missing.yaml")


def test_text_and_mapping_give_the_files_run():
    path = CONFIGS / "paper_simulation.yaml"
    text = path.read_text()
    from_file = pera.run(pera.load_scenario(path, SHORT))
    from_text = pera.run(pera.load_scenario_text(text, SHORT))
    # PyYAML reads 1.0e-3 as a float and 1e-3 as a str (YAML 1.1); the loader reads both as the
    # number, as a file's text.
    from_mapping = pera.run(pera.load_scenario_mapping(yaml.safe_load(text), SHORT))
    same_run(from_file, from_text)
    same_run(from_file, from_mapping)
    with pytest.raises(ValueError, match=r"<text>:\d+:\d+: controller.alpha"):
        pera.load_scenario_text(text.replace("alpha: [11.0, 1.7, 6.0]", "alpha: [11.0, 1.7]"))
    with pytest.raises(ValueError, match="duration"):
        pera.load_scenario_mapping({"plant": {"type": "model", "model": "paper"}})
    with pytest.raises(TypeError):
        pera.load_scenario_mapping([("duration", 1)])


def test_with_overrides_of_a_gain_reuses_the_inverse_kinematics(tmp_path):
    # A copy of a Cartesian scenario (its path solved by inverse kinematics at compile time),
    # whose file is then broken: a variation must read nothing, only compile what changed.
    scenario_file = tmp_path / "cartesian.yaml"
    shutil.copy(CONFIGS / "examples" / "pera_cartesian_waypoints.yaml", scenario_file)
    base = pera.load_scenario(scenario_file, SHORT)
    scenario_file.write_text("not: a scenario\n")
    before = pera.build_counts()
    varied = base.with_overrides({"controller.beta": [50.0, 35.0, 35.0]})
    after = pera.build_counts()
    assert after["inverse_kinematics"] == before["inverse_kinematics"]
    assert after["target_trajectories"] == before["target_trajectories"]
    assert varied.overrides == base.overrides + ["controller.beta=[50, 35, 35]"]
    assert "beta: [40.0, 30.0, 30.0]" in base.yaml  # the base is unchanged
    # The variation is the scenario loaded with all its overrides at once.
    shutil.copy(CONFIGS / "examples" / "pera_cartesian_waypoints.yaml", scenario_file)
    direct = pera.load_scenario(scenario_file, dict(SHORT, **{"controller.beta": [50, 35, 35]}))
    same_run(pera.run(varied), pera.run(direct))
    # A change of the path itself solves it again: the counter does move.
    before = pera.build_counts()
    moved = base.with_overrides({"trajectory.posture": [0.0, 0.0, 1.3]})
    assert pera.build_counts()["inverse_kinematics"] == before["inverse_kinematics"] + 1
    assert "posture: [0, 0, 1.3]" in moved.yaml
    with pytest.raises(ValueError, match="controller.beta"):
        base.with_overrides({"controller.beta": [1.0, 2.0]})


def test_with_overrides_of_a_csv_scenario_reads_no_file(tmp_path):
    for name in ("pera_csv.yaml", "pera_csv.csv"):
        shutil.copy(CONFIGS / "examples" / name, tmp_path / name)
    base = pera.load_scenario(tmp_path / "pera_csv.yaml", SHORT)
    # Other waypoints in the same file: a variation that read it would track them.
    (tmp_path / "pera_csv.csv").write_text(
        "t_s,shoulder_pitch,shoulder_yaw,elbow_pitch\n0,0,0,0.5\n2.5,0.3,0.3,0.3\n")
    varied = base.with_overrides({"controller.alpha": [10.0, 1.6, 5.5]})
    # The file's second waypoint as loaded (a C2 spline passes through its knots: 1e-12).
    np.testing.assert_allclose(pera.Controller(varied).desired(2.5)["q"], [0.2, -0.2, 0.9],
                               atol=1e-12)
    reread = pera.load_scenario(tmp_path / "pera_csv.yaml", SHORT)
    np.testing.assert_allclose(pera.Controller(reread).desired(2.5)["q"], [0.3, 0.3, 0.3],
                               atol=1e-12)


def waypoint_trajectories(tmp_path):
    times, q = [0.0, 1.0, 2.0], [[0.0, 0.0, 0.5], [0.2, -0.1, 0.9], [0.1, 0.1, 0.7]]
    csv = tmp_path / "waypoints.csv"
    csv.write_text("t_s,shoulder_pitch,shoulder_yaw,elbow_pitch\n" +
                   "".join(f"{t},{a},{b},{c}\n" for t, (a, b, c) in zip(times, q)))
    return times, q, {"type": "waypoints", "times": times, "q": q}, {"type": "csv", "file": str(csv)}


def test_from_urdf_takes_every_trajectory_type(tmp_path):
    times, q, waypoints, csv = waypoint_trajectories(tmp_path)
    hold = pera.Controller.from_urdf(PERA_URDF, trajectory={"type": "hold", "q": [0.1, 0.2, 0.3]},
                                     **GAINS)
    d = hold.desired(3.0)
    np.testing.assert_array_equal(d["q"], [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(d["q_dot"], [0.0, 0.0, 0.0])
    # Waypoints and the same points from a CSV file: the spline passes through each, at rest
    # at both ends (a C2 spline's interpolation is exact at its knots: to rounding, 1e-12).
    for trajectory in (waypoints, csv):
        c = pera.Controller.from_urdf(PERA_URDF, trajectory=trajectory, **GAINS)
        for t, qi in zip(times, q):
            np.testing.assert_allclose(c.desired(t)["q"], qi, atol=1e-12)
        np.testing.assert_allclose(c.desired(0.0)["q_dot"], 0.0, atol=1e-12)
    # The Cartesian types (inverse kinematics on the URDF's chain) against the same section in
    # a scenario on the same URDF; and the joint circle, which the closed-loop test checks
    # against a run.
    sections = {
        "circle": {"type": "circle", "radius": 0.2, "period": 10.0},
        "cartesian_circle": {"type": "cartesian_circle", "center": [-0.35, 0.0, -0.35],
                             "normal": [1.0, 0.0, 0.0], "radius": 0.05, "period": 4.0,
                             "posture": [0.0, 0.0, 1.2]},
        "cartesian_waypoints": {"type": "cartesian_waypoints", "times": [0.0, 2.0],
                                "points": [[-0.44, 0.0, -0.5], [-0.4, 0.1, -0.4]],
                                "posture": [0.0, 0.0, 1.2]},
    }
    for name, section in sections.items():
        c = pera.Controller.from_urdf(PERA_URDF, trajectory=section, **GAINS)
        s = pera.load_scenario_mapping({
            "duration": 10.0, "plant": {"type": "model", "model": "urdf", "urdf": str(PERA_URDF)},
            "controller": dict({"type": "saturated", "model": "urdf", "urdf": str(PERA_URDF)},
                               **GAINS),
            "trajectory": section, "initial_state": {"q_offset_from_desired": [0, 0, 0]}})
        for t in (0.0, 0.7, 1.9):
            np.testing.assert_array_equal(c.desired(t)["q"], pera.Controller(s).desired(t)["q"],
                                          err_msg=name)
        u, status = c.update(0.0, c.desired(0.0)["q"])
        assert status == "ok" and np.all(np.isfinite(u)), name
    with pytest.raises(ValueError, match="trajectory.type"):
        pera.Controller.from_urdf(PERA_URDF, trajectory={"type": "spiral"}, **GAINS)


def test_from_urdf_designs_gains_as_a_scenario_does():
    s = pera.load_scenario(CONFIGS / "bullet_auto_gains.yaml")
    designed = pera.Controller.from_urdf(
        PERA_URDF, gains="auto", q0=[0.0, 0.0, 0.0], duration=30.0, control_period=1e-3,
        trajectory={"type": "circle", "radius": 0.2, "period": 10.0, "approach_duration": 5.0})
    scenario_gains = pera.Controller(s).gains
    assert set(designed.gains) == {"alpha", "beta", "K_c", "R_c"}
    for key, value in designed.gains.items():
        np.testing.assert_array_equal(value, scenario_gains[key], err_msg=key)
        assert np.all(value > 0), key
    # The design keeps each alpha below its joint's limit (the rest is gravity's headroom).
    assert np.all(designed.gains["alpha"] < s.torque_limits)
    # Gains given beside `auto` are kept.
    kept = pera.Controller.from_urdf(
        PERA_URDF, gains="auto", K_c=[1.0, 2.0, 0.1], trajectory={"type": "hold", "q": [0, 0, 0.5]})
    np.testing.assert_array_equal(kept.gains["K_c"], [1.0, 2.0, 0.1])
    with pytest.raises(ValueError, match="gains"):
        pera.Controller.from_urdf(PERA_URDF, gains="manual", trajectory={"type": "hold",
                                                                         "q": [0, 0, 0]})


def test_run_to_pandas_and_joint_names():
    s = pera.load_scenario(CONFIGS / "paper_simulation.yaml", SHORT)
    run = pera.run(s)
    frame = run.to_pandas()
    assert list(frame.columns) == list(run.trajectory) == s.columns
    assert len(frame) == len(run.trajectory["t_s"])
    for name, values in run.trajectory.items():
        np.testing.assert_array_equal(frame[name].to_numpy(), values)
    # The paper's model is the PERA: its joints carry pera.urdf's names; a URDF scenario its own.
    assert s.joint_names == run.joint_names == frame.attrs["joint_names"] == PERA_JOINTS
    urdf = pera.load_scenario(CONFIGS / "arms" / "planar2_hold.yaml", SHORT)
    names = [j.get("name") for j in _urdf_joints(urdf)]
    assert urdf.joint_names == names and len(names) == urdf.dof


def _urdf_joints(s):
    """The moving joints of the scenario's URDF (a path relative to the source tree), read with
    the standard library's XML parser."""
    import xml.etree.ElementTree as ET

    urdf = SOURCE / yaml.safe_load(pathlib.Path(s.source).read_text())["plant"]["urdf"]
    return [j for j in ET.parse(urdf).getroot().iter("joint") if j.get("type") != "fixed"]


def test_sweep_returns_the_table_of_its_runs():
    base = pera.load_scenario(CONFIGS / "examples" / "pera_cartesian_waypoints.yaml", SHORT)
    betas = [[40.0, 30.0, 30.0], [60.0, 45.0, 45.0]]
    before = pera.build_counts()
    table = pera.sweep(base, {"controller.beta": betas, "metrics.error_threshold": [0.01, 0.05]},
                       threads=2)
    # Four runs sharing the base's path: no inverse kinematics solved again.
    assert pera.build_counts()["inverse_kinematics"] == before["inverse_kinematics"]
    assert len(table) == 4 and list(table["run"]) == [0, 1, 2, 3]
    assert table.columns[:6] == ["run", "controller.beta", "controller.beta[0]",
                                 "controller.beta[1]", "controller.beta[2]",
                                 "metrics.error_threshold"]
    assert table["status"] == ["completed"] * 4
    np.testing.assert_array_equal(table["controller.beta[1]"], [30.0, 30.0, 45.0, 45.0])
    key = "tracking_error.max_abs_after_settle_rad[2]"
    for i, (beta, bound) in enumerate([(b, e) for b in betas for e in (0.01, 0.05)]):
        one = pera.run(base.with_overrides({"controller.beta": beta,
                                            "metrics.error_threshold": bound}))
        assert table[key][i] == one.summary["tracking_error"]["max_abs_after_settle_rad"][2]
    frame = table.to_pandas()
    assert list(frame.columns) == table.columns and len(frame) == 4
    # A value that makes no valid scenario is an invalid run, with the loader's message.
    bad = pera.sweep(base, {"controller.alpha": [[11.0, 1.7, 6.0], [11.0, -1.0, 6.0]]})
    assert bad["status"] == ["completed", "invalid"]
    assert "controller.alpha[1]" in bad["failure"][1] and bad["failure"][0] is None


def test_stubs_and_docstrings_cover_the_api():
    stub = pathlib.Path(pera.__file__).with_name("__init__.pyi")
    assert (stub.parent / "py.typed").is_file()
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(pera.__all__) <= declared
    for name in pera.__all__:
        assert getattr(pera, name).__doc__, name
    for cls in (pera.Scenario, pera.Run, pera.Controller):
        stubbed = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls.__name__)
        members = {n.name for n in stubbed.body if isinstance(n, ast.FunctionDef)}
        public = {m for m in dir(cls) if not m.startswith("_")}
        assert public <= members, (cls.__name__, public - members)
    assert pera.__version__.count(".") == 2
