"""trajectory.npy (output.format: npy) against trajectory.csv, read by NumPy and by the module.

The same scenario is run twice by the pera command, once to each format: numpy.load(allow_pickle=
False) takes the .npy (a structured array of float64 named as the CSV's columns) and every value
equals the CSV's to the last bit (the CSV's shortest round-trip text reads back as the same
double; NaN, which H_J may hold, compares as NaN). pera.read_trajectory reads either into the
dict pera.run gives.
"""
import os
import subprocess

import numpy as np
import pytest

import pera

SOURCE = os.environ.get("PERA_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
PAPER = os.path.join(SOURCE, "configs", "paper_simulation.yaml")


def run_folder(tmp_path, name, sets):
    out = tmp_path / name
    args = [os.environ["PERA_EXE"], "run", PAPER, "--out", str(out), "--quiet",
            "--set", "duration=2", "--set", "metrics.settle_time=1",
            "--set", "output.snapshots.final=false", "--set", "output.figures=false"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True)
    return out


def csv_table(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    values = np.loadtxt(path, delimiter=",", skiprows=1, dtype=np.float64, ndmin=2)
    return header, values


def same_bits(a, b):
    """Equal to the last bit, NaN where both are NaN."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.all((a.view(np.uint64) == b.view(np.uint64)) |
                                              (np.isnan(a) & np.isnan(b))))


@pytest.mark.parametrize("columns", [None, "[q, u_cmd, H_J]"])
def test_npy_loads_with_numpy_and_equals_the_csv_to_the_last_bit(tmp_path, columns):
    sets = [] if columns is None else [f"output.columns={columns}"]
    csv_dir = run_folder(tmp_path, "csv", sets)
    npy_dir = run_folder(tmp_path, "npy", sets + ["output.format=npy"])
    assert not (npy_dir / "trajectory.csv").exists()
    table = np.load(npy_dir / "trajectory.npy", allow_pickle=False)
    header, values = csv_table(csv_dir / "trajectory.csv")
    assert table.ndim == 1 and table.shape[0] == values.shape[0] == 2001
    assert list(table.dtype.names) == header
    assert all(table.dtype[name] == np.dtype(np.float64) for name in header)
    for i, name in enumerate(header):
        assert same_bits(table[name], values[:, i]), name
    if columns is not None:
        assert header == ["t_s", "q1_rad", "q2_rad", "q3_rad", "u_cmd1_Nm", "u_cmd2_Nm",
                          "u_cmd3_Nm", "H_J"]
    # The module reads both files into the same dict.
    from_csv = pera.read_trajectory(str(csv_dir / "trajectory.csv"))
    from_npy = pera.read_trajectory(str(npy_dir / "trajectory.npy"))
    assert list(from_csv) == list(from_npy) == header
    for name in header:
        assert same_bits(from_csv[name], from_npy[name]), name
        assert same_bits(from_npy[name], table[name]), name


def test_the_module_runs_the_chosen_columns(tmp_path):
    s = pera.load_scenario(PAPER, {"duration": 1, "metrics.settle_time": 0.5,
                                   "output.snapshots": False, "output.figures": False,
                                   "output.columns": ["e", "q"]})
    assert s.columns == ["t_s", "q1_rad", "q2_rad", "q3_rad", "e1_rad", "e2_rad", "e3_rad"]
    assert list(pera.run(s).trajectory) == s.columns


def test_read_trajectory_refuses_a_file_pera_could_not_have_written(tmp_path):
    bad = tmp_path / "trajectory.npy"
    np.save(bad, np.arange(6, dtype=np.float64))  # a plain array: no field names
    with pytest.raises(ValueError, match="trajectory.npy: npy header: descr is not a list"):
        pera.read_trajectory(str(bad))
