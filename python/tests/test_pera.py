"""The Python module against the pera command and against itself (docs/python.md).

ctest runs this file with PYTHONPATH set to the module's build folder, PERA_EXE to the pera
command and PERA_SOURCE_DIR to the source tree (python/CMakeLists.txt).
"""
import csv
import math
import os
import re
import signal
import subprocess
import threading
import time

import numpy as np
import pytest
import yaml

import pera

SOURCE = os.environ.get("PERA_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIGS = os.path.join(SOURCE, "configs")
PERA_URDF = os.path.join(SOURCE, "assets", "pera", "pera.urdf")


def config(name):
    return os.path.join(CONFIGS, name + ".yaml")


class SummaryLoader(yaml.SafeLoader):
    """PyYAML reads YAML 1.1, where 1e-05, inf and nan are strings; pera writes numbers as
    std::to_chars' shortest round-trip text (summary.yaml, scenario.yaml), which the module reads
    as floats (YAML 1.2's core schema, plus to_chars' inf and nan). This loader reads them the
    same way, so that dicts compare value by value."""


SummaryLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?|inf|nan)$"),
    list("-+0123456789in"),
)


def pera_run_folder(tmp_path, scenario_file, overrides):
    """`pera run` into a fresh folder, no pictures; returns the folder."""
    out = tmp_path / "run"
    args = [os.environ["PERA_EXE"], "run", scenario_file, "--out", str(out), "--quiet"]
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    args += ["--set", "output.snapshots.final=false", "--set", "output.figures=false"]
    subprocess.run(args, check=True)
    return out


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    return {name: values[:, i] for i, name in enumerate(header)}, header


# The paper's simulation on its model plant, and the experiment on the Bullet PERA with friction,
# 16-bit encoders, the approach blend and seeded encoder noise: each override given both as
# --set text and as a Python value.
CASES = {
    "paper_simulation": ({"duration": "3", "metrics.settle_time": "1"},
                         {"duration": 3, "metrics.settle_time": 1.0}),
    "bullet_experiment": ({"duration": "1", "metrics.settle_time": "0.5",
                           "plant.sensors.noise_std": "[1e-4,1e-4,2e-4]",
                           "plant.sensors.seed": "7"},
                          {"duration": 1.0, "metrics.settle_time": 0.5,
                           "plant.sensors.noise_std": np.array([1e-4, 1e-4, 2e-4]),
                           "plant.sensors.seed": 7}),
    # The same URDF plant on the second engine (docs/engines.md).
    "bullet_urdf_model": ({"duration": "1", "metrics.settle_time": "0.5", "plant.type": "mujoco"},
                          {"duration": 1.0, "metrics.settle_time": 0.5, "plant.type": "mujoco"}),
}


@pytest.mark.skipif("PERA_EXE" not in os.environ, reason="needs the pera command (ctest sets it)")
@pytest.mark.parametrize("name", sorted(CASES))
def test_run_equals_pera_run(tmp_path, name):
    cli_set, py_set = CASES[name]
    folder = pera_run_folder(tmp_path, config(name), cli_set)
    run = pera.run(pera.load_scenario(config(name), py_set))
    assert run.status == "completed"

    csv_columns, header = read_csv(folder / "trajectory.csv")
    assert list(run.trajectory) == header
    for column in header:
        # Exact: trajectory.csv holds shortest round-trip numbers, which read back as the same
        # doubles, and both runs are the same deterministic code on the same inputs.
        np.testing.assert_array_equal(run.trajectory[column], csv_columns[column], err_msg=column)

    summary_text = (folder / "summary.yaml").read_text()
    assert run.summary_yaml == summary_text
    assert run.summary == yaml.load(summary_text, Loader=SummaryLoader)
    assert run.summary["ticks"] == len(run.trajectory["t_s"])
    # Typed, not parsed: a count is an int, a measured number a float even when it is whole.
    assert type(run.summary["ticks"]) is int
    assert all(type(x) is int for x in run.summary["torque"]["clamp_count"])
    assert all(type(x) is float for x in run.summary["tracking_error"]["max_abs_after_settle_rad"])
    assert list(run.summary) == list(yaml.load(summary_text, Loader=SummaryLoader))


def assert_same_runs(a, b):
    assert list(a.trajectory) == list(b.trajectory)
    for column in a.trajectory:
        np.testing.assert_array_equal(a.trajectory[column], b.trajectory[column], err_msg=column)
    assert a.summary_yaml == b.summary_yaml


def test_the_engines_agree_through_the_module():
    # Bullet and MuJoCo on the same scenario: the same joint angles to 1e-9 rad (the engines'
    # closed-loop agreement, tests/scenario/engine_agreement_test.cpp; measured ~1e-15 here).
    scenarios = {engine: pera.load_scenario(config("bullet_urdf_model"), {
        "duration": 1.0, "metrics.settle_time": 0.5, "plant.type": engine})
        for engine in ("bullet", "mujoco")}
    assert yaml.load(scenarios["mujoco"].yaml, Loader=SummaryLoader)["plant"]["type"] == "mujoco"
    runs = {engine: pera.run(s) for engine, s in scenarios.items()}
    for i in (1, 2, 3):
        q = f"q{i}_rad"
        np.testing.assert_allclose(runs["mujoco"].trajectory[q], runs["bullet"].trajectory[q],
                                   rtol=0, atol=1e-9, err_msg=q)


def test_threads_give_the_numbers_of_sequential_runs():
    scenarios = [
        pera.load_scenario(config("paper_simulation"), {"duration": 4, "metrics.settle_time": 2}),
        pera.load_scenario(config("bullet_urdf_model"), {"duration": 1.5,
                                                         "metrics.settle_time": 1}),
    ]
    sequential = [pera.run(s) for s in scenarios]
    parallel = [None, None]

    def work(i):
        parallel[i] = pera.run(scenarios[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for seq, par in zip(sequential, parallel):
        assert par is not None and par.status == "completed"
        assert_same_runs(seq, par)


def test_overrides_take_python_values():
    s = pera.load_scenario(config("paper_simulation"), {
        "name": "from_python",
        "duration": np.float64(2.5),
        "metrics.settle_time": 1,
        "controller.alpha": np.array([10.0, 1.5, 5.0]),
        "controller.beta": (40, 30, 30),
        "plant.sensors": {"noise_std": [1e-5, 0, 2e-5], "seed": np.int64(3)},
        "output.figures": False,
        "initial_state.q": [0.1, -0.2, float("0.3")],
    })
    assert s.name == "from_python"
    assert s.duration == 2.5 and s.ticks == 2501 and s.dof == 3
    as_run = yaml.load(s.yaml, Loader=SummaryLoader)
    assert as_run["controller"]["alpha"] == [10.0, 1.5, 5.0]
    assert as_run["controller"]["beta"] == [40, 30, 30]
    assert as_run["plant"]["sensors"] == {"noise_std": [1e-5, 0, 2e-5], "seed": 3}
    assert as_run["output"]["figures"] is False
    np.testing.assert_array_equal(s.q0, [0.1, -0.2, 0.3])
    np.testing.assert_array_equal(s.torque_limits, [18.77, 3.32, 7.72])


def test_override_errors_are_the_loaders_one_line_messages():
    with pytest.raises(ValueError) as e:
        pera.load_scenario(config("paper_simulation"), {"controller.alpha": [1, 2]})
    assert str(e.value) == ("--set controller.alpha=[1, 2]: controller.alpha: expected a list of 3 "
                            "numbers (one per joint), got 2")
    with pytest.raises(ValueError, match=r"controller\.alpha\[0\]: must be positive"):
        pera.load_scenario(config("paper_simulation"), {"controller.alpha": [-11, 1.7, 6]})
    with pytest.raises(ValueError, match="no_such_key"):
        pera.load_scenario(config("paper_simulation"), {"controller.no_such_key": 1})
    with pytest.raises(ValueError, match="missing.yaml"):
        pera.load_scenario(os.path.join(CONFIGS, "missing.yaml"))
    with pytest.raises(TypeError):
        pera.load_scenario(config("paper_simulation"), {"duration": object()})
    with pytest.raises(TypeError):
        pera.load_scenario(config("paper_simulation"), {1: 2})


def test_override_values_that_hold_themselves_or_nest_deep_raise_value_error():
    # A list that contains itself, and one nested 2e5 deep, recursed until the interpreter's
    # stack ran out (SIGSEGV); the converter stops at 32 levels.
    itself = []
    itself.append(itself)
    deep = [1.0]
    for _ in range(200000):
        deep = [deep]
    deep_dict = {}
    node = deep_dict
    for _ in range(100):
        node["a"] = {}
        node = node["a"]
    for value in (itself, deep, deep_dict):
        with pytest.raises(ValueError, match="nested more than 32 levels deep"):
            pera.load_scenario(config("paper_simulation"), {"controller.alpha": value})
    # 32 levels are still read (and refused by the loader for what they are, not by depth).
    ok = [1.0]
    for _ in range(31):
        ok = [ok]
    with pytest.raises(ValueError, match="controller.alpha"):
        pera.load_scenario(config("paper_simulation"), {"controller.alpha": ok})


def test_controller_from_a_scenario_reproduces_the_runs_torques():
    s = pera.load_scenario(config("paper_simulation"), {"duration": 2, "metrics.settle_time": 1,
                                                        "torque_limits": [18.77, 3.32, 5.0]})
    run = pera.run(s)
    assert s.decimation == 1  # every tick recorded: the controller sees every tick's q
    tr = run.trajectory
    c = pera.Controller(s)
    n = s.dof
    statuses = set()
    for k, t in enumerate(tr["t_s"]):
        q = [tr[f"q_meas{i}_rad"][k] for i in range(1, n + 1)]
        u, status = c.update(t, q)
        statuses.add(status)
        # Exact: the same law on the same measured angles in the same order.
        np.testing.assert_array_equal(u, [tr[f"u{i}_Nm"][k] for i in range(1, n + 1)])
        np.testing.assert_array_equal(c.command, [tr[f"u_cmd{i}_Nm"][k] for i in range(1, n + 1)])
        np.testing.assert_array_equal(c.x_c, [tr[f"x_c{i}_rad"][k] for i in range(1, n + 1)])
        clamped = [tr[f"clamped{i}_flag"][k] == 1 for i in range(1, n + 1)]
        assert c.clamped == clamped
        assert status == ("clamped" if any(clamped) else "ok")
    # The lowered joint-3 limit (5 N m, its command peaks at 7.45 N m) clamps some ticks.
    assert statuses == {"ok", "clamped"}
    assert run.summary["torque"]["clamp_count"][2] > 0


def test_controller_from_urdf_is_the_scenarios_controller():
    s = pera.load_scenario(config("bullet_urdf_model"), {"duration": 1, "metrics.settle_time": 0.5})
    run = pera.run(s)
    from_scenario = pera.Controller(s)
    from_urdf = pera.Controller.from_urdf(
        PERA_URDF, trajectory={"type": "circle", "radius": 0.2, "period": 10.0},
        alpha=[11.0, 1.7, 6.0], beta=[40.0, 30.0, 30.0], K_c=[1.0, 2.0, 0.1], R_c=[0.4, 0.11, 0.5],
        control_period=1e-3)
    assert from_urdf.dof == 3
    tr = run.trajectory
    for k, t in enumerate(tr["t_s"]):
        q = np.array([tr[f"q_meas{i}_rad"][k] for i in range(1, 4)])
        u_a, status_a = from_scenario.update(t, q)
        u_b, status_b = from_urdf.update(t, q)
        np.testing.assert_array_equal(u_a, u_b)
        np.testing.assert_array_equal(u_b, [tr[f"u{i}_Nm"][k] for i in range(1, 4)])
        assert status_a == status_b == "ok"
    np.testing.assert_array_equal(from_urdf.desired(0.25)["q"],
                                  [tr[f"q_d{i}_rad"][250] for i in range(1, 4)])


def test_controller_faults_are_latched_until_reset():
    c = pera.Controller.from_urdf(
        PERA_URDF, trajectory={"type": "hold", "q": [0.0, 0.0, 0.0]}, alpha=[11.0, 1.7, 6.0],
        beta=[40.0, 30.0, 30.0], K_c=[1.0, 2.0, 0.1], R_c=[0.4, 0.11, 0.5],
        torque_limits=[18.77, 3.32, 7.72], control_period=1e-3)
    u, status = c.update(0.0, [math.nan, 0.0, 0.0])
    # No finite q since the reset: the safe torque is zero (docs/controller_realtime.md).
    assert status == "non_finite_input" and c.fault
    np.testing.assert_array_equal(u, [0.0, 0.0, 0.0])
    _, status = c.update(1e-3, [0.0, 0.0, 0.0])
    assert status == "non_finite_input"  # latched
    _, status = c.update(0.5e-3, [0.0, 0.0, 0.0])
    assert status == "non_finite_input"
    c.reset()
    u, status = c.update(0.0, [0.0, 0.0, 0.0])
    assert status == "ok" and not c.fault
    _, status = c.update(-1.0, [0.0, 0.0, 0.0])
    assert status == "time_reversed"
    c.reset()
    _, status = c.update(0.0, [0.0, 0.0])
    assert status == "wrong_size"
    c.reset()
    c.update(0.0, [0.0, 0.0, 0.0])
    _, status = c.update(5e-3, [0.0, 0.0, 0.0])  # 5 periods later, beyond 1.5 periods
    assert status == "late"


def test_controller_rejects_bad_gains_and_true_velocity_baselines():
    with pytest.raises(ValueError):
        pera.Controller.from_urdf(PERA_URDF, trajectory={"type": "hold", "q": [0, 0, 0]},
                                  alpha=[11.0, 1.7], beta=[40.0, 30.0, 30.0], K_c=[1.0, 2.0, 0.1],
                                  R_c=[0.4, 0.11, 0.5])
    with pytest.raises(ValueError, match="trajectory.type"):
        pera.Controller.from_urdf(PERA_URDF, trajectory={"type": "spiral"}, alpha=[1, 1, 1],
                                  beta=[1, 1, 1], K_c=[1, 1, 1], R_c=[1, 1, 1])
    with pytest.raises(ValueError):
        pera.Controller.from_urdf(os.path.join(SOURCE, "missing.urdf"),
                                  trajectory={"type": "hold", "q": [0, 0, 0]}, alpha=[1, 1, 1],
                                  beta=[1, 1, 1], K_c=[1, 1, 1], R_c=[1, 1, 1])
    s = pera.load_scenario(config("bullet_experiment"), {
        "controller": {"type": "pd_gravity", "model": "paper", "K_p": [100, 100, 100],
                       "K_d": [10, 10, 10]}})
    with pytest.raises(ValueError, match="true joint velocity"):
        pera.Controller(s)


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_run_and_raises_keyboard_interrupt():
    # 3e6 ticks: seconds of work at any speed this machine has (0.6 us a tick would still be
    # 1.8 s), against a signal 0.3 s after the start; rows every second keep the memory small.
    s = pera.load_scenario(config("paper_simulation"),
                           {"duration": 3000, "output.decimation": 1000})
    timer = threading.Timer(0.3, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as e:
            pera.run(s)
            time.sleep(60)  # reached only if the run ignored the signal and completed
    finally:
        timer.cancel()
    # Raised from within pera.run, not after it returned.
    assert "pera.run(s)" in str(e.traceback[-1].statement)
