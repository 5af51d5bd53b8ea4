"""Tests of the Python module: the same numbers as the `bogie` command (the straight-track linear
critical speed, a 2 s simulation bit for bit), its exceptions, and a contact table round trip.
Run by ctest (test python_bogie) with PYTHONPATH=build/python, BOGIE_EXE the command and
BOGIE_SOURCE_DIR the source tree."""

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

import bogie

SOURCE = os.environ.get("BOGIE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("BOGIE_EXE", os.path.join(SOURCE, "build", "bogie"))
STRAIGHT = os.path.join(SOURCE, "examples", "scenarios", "straight.yaml")
CURVE = os.path.join(SOURCE, "examples", "scenarios", "curve-r1000.yaml")


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True, cwd=SOURCE)
    return p.returncode, p.stdout + p.stderr


def assert_columns_equal_csv(path, columns, arrays, rtol):
    """The file's header is `columns` and each of its columns equals arrays[name] to rtol (the
    file's precision)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert header == columns
    for i, name in enumerate(header):
        np.testing.assert_allclose(arrays[name], data[:, i], rtol=rtol, atol=1e-300, err_msg=name)


@pytest.fixture(scope="module")
def straight():
    return bogie.load_scenario(STRAIGHT, model="reference")


def test_scenario_values_and_overrides(straight):
    assert straight.speed_mps == 130
    assert straight.model == "reference"
    assert bogie.load_scenario(STRAIGHT).model == "reference"  # the file's model: reference"
    assert straight.radius_m is None
    s = straight.with_values({"track.radius_m": 2000, "parameters.k1_N_per_m": 3.646e6,
                              "end_time_s": 2.0})
    assert s.radius_m == 2000 and s.end_time_s == 2.0
    assert s.parameters["k1_N_per_m"] == 3.646e6
    assert straight.parameters["k1_N_per_m"] == 1823000  # the original is unchanged
    assert s.overrides == ["track.radius_m=2000", "parameters.k1_N_per_m=3646000.0",
                           "end_time_s=2.0"]


# The acceptance numbers: 117.28 m/s (the README's linear critical speed), the same line as
# `bogie eigen --speeds 100:0.5:130`, to the printed digits; and with k1 doubled 115.72 m/s.
def test_linear_critical_speed_equals_the_command(straight, tmp_path):
    r = bogie.linear_critical_speed(straight, np.arange(100, 130.01, 0.5))
    assert r.found
    code, out = run("eigen", STRAIGHT, "--model", "reference", "--speeds", "100:0.5:130",
                    "--no-plots", "--out", str(tmp_path / "e"))
    assert code == 0, out
    m = re.search(r"linear critical speed: ([0-9.]+) m/s \(([0-9.]+) Hz\)", out)
    assert m, out
    assert f"{r.speed_mps:.2f}" == m.group(1) == "117.28"
    assert f"{r.frequency_Hz:.3f}" == m.group(2)
    k1 = bogie.linear_critical_speed(straight.with_values({"parameters.k1_N_per_m": 3646000}),
                                     np.arange(100, 130.01, 0.5))
    assert f"{k1.speed_mps:.2f}" == "115.72"


# A 2 s run at 130 m/s: the states equal the command's states.csv (12 significant digits, its
# precision) at all 2001 outputs, and its final_state.csv (17 digits) bit for bit.
def test_simulation_equals_the_command(straight, tmp_path):
    s = straight.with_values({"end_time_s": 2.0})
    r = bogie.simulate(s)
    assert r.states["q1"].shape == (2001,)
    assert r.run["model"] == "reference" and r.run["parameter_set"]["name"] == "report"
    code, out = run("simulate", STRAIGHT, "--model", "reference", "--set", "end_time_s=2.0", "-q",
                    "--out", str(tmp_path / "cli"))
    assert code == 0, out
    assert_columns_equal_csv(tmp_path / "cli" / "states.csv", r.columns, r.states, 1e-11)
    with open(tmp_path / "cli" / "final_state.csv") as f:
        final = list(csv.reader(f))
    assert final[0] == r.columns
    for name, text in zip(final[0], final[1]):
        assert r.states[name][-1] == float(text), name  # 17 digits: the same double
    # the contact quantities equal contact.csv's (10 significant digits, its precision)
    assert_columns_equal_csv(tmp_path / "cli" / "contact.csv", r.contact_columns, r.contacts,
                             1e-9)


def test_pandas_when_installed(straight):
    pandas = pytest.importorskip("pandas")
    r = bogie.simulate(straight.with_values({"end_time_s": 0.01}))
    df = r.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == r.columns


def test_equilibrium_and_eigenvalues():
    curve = bogie.load_scenario(CURVE, model="reference")
    e = bogie.equilibrium(curve)
    assert abs(e["q1_m"] - 4.3528e-3) < 1e-7  # `bogie equilibrium` prints 4.3528 mm
    assert e["stable"] == 1
    ev = bogie.eigenvalues(bogie.load_scenario(STRAIGHT, model="reference"), 120.0)
    assert ev["eigenvalues"].dtype == np.complex128
    assert ev["hunting"].real > 0  # above 117.28 m/s the hunting mode grows
    assert 4.0 < ev["frequency_Hz"][np.argmin(abs(ev["eigenvalues"] - ev["hunting"]))] < 5.5


def test_input_errors_name_file_and_line(tmp_path):
    with pytest.raises(bogie.InputError) as e:
        bogie.load_scenario(str(tmp_path / "missing.yaml"))
    assert e.value.file.endswith("missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("speed_mps: 30\nend_time_s: 1\nspeed: 4\n")
    with pytest.raises(bogie.InputError) as e:
        bogie.load_scenario(str(bad))
    assert e.value.line == 3 and "unknown key 'speed'" in str(e.value)
    with pytest.raises(bogie.InputError) as e:
        bogie.load_scenario(STRAIGHT).with_values({"parameters.k1_N_per_mm": 1.0})
    assert "did you mean k1_N_per_m" in str(e.value)
    with pytest.raises(ValueError):  # InputError is a ValueError
        bogie.load_scenario(STRAIGHT, model="nosuch")


# A derailment raises DerailmentError with the time and wheelset, as the command exits 3: the
# report's bogie at 145 m/s reaches the table's +-17 mm (tests/stability/test_grid_sweep and the
# sweep's limit-cycle column measure the same run).
def test_derailment_raises_with_time(straight, tmp_path):
    code, out = run("simulate", STRAIGHT, "--model", "reference", "--set", "speed_mps=145",
                    "--set", "end_time_s=20", "-q", "--out", str(tmp_path / "derail"))
    assert code == 3, out
    with pytest.raises(bogie.DerailmentError) as e:
        bogie.simulate(straight.with_values({"speed_mps": 145, "end_time_s": 20}))
    m = re.search(r"derailment: (front|rear) wheelset .* \(at t = ([0-9.]+) s;", out)
    assert m, out
    assert e.value.wheelset == m.group(1)
    assert abs(e.value.time_s - float(m.group(2))) < 1e-4  # printed to 0.1 ms
    assert e.value.result is not None and e.value.result.t[-1] <= e.value.time_s + 1e-9


def test_solver_error_when_no_critical_speed(straight):
    # started at 30 m/s, below the nonlinear critical speed (52.3 m/s): no hunting attractor to
    # follow down, which the command reports with exit status 4
    with pytest.raises(bogie.SolverError) as e:
        bogie.nonlinear_critical_speed(straight.with_values({"analysis.start_speed_mps": 30,
                                                             "analysis.settle_s": 2}))
    assert "does not hunt at the start speed 30.00 m/s" in str(e.value)


def test_table_round_trip(tmp_path):
    t = bogie.Table.read("report-equivalent")
    assert len(t) > 100 and t.y_min_m < 0 < t.y_max_m
    cols = t.columns
    assert list(cols) == bogie.Table.columns_names
    path = tmp_path / "copy.dat"
    t.write(str(path), "round trip")
    back = bogie.Table.read(str(path))
    for name in cols:
        assert np.array_equal(back.columns[name], cols[name]), name  # 17 digits: bit for bit
    again = bogie.Table.from_columns(cols)
    row = again.interpolate(0.0)
    assert row["N_N"] == pytest.approx(cols["N_N"][np.argmin(abs(cols["y_m"]))])
    with pytest.raises(bogie.DerailmentError):
        t.interpolate(1.0)
    bad = dict(cols)
    bad["N_N"] = -bad["N_N"]
    with pytest.raises(bogie.InputError):
        bogie.Table.from_columns(bad)


# The conicity of the report-equivalent table equals `bogie table conicity`'s printed row
# (4 decimals): amplitude 3 mm, Klingel and harmonic conicity.
def test_conicity_equals_the_command():
    c = bogie.conicity("report-equivalent", [0.002, 0.003])
    code, out = run("table", "conicity", "--table", "report-equivalent", "--amplitudes", "2:1:3")
    assert code == 0, out
    rows = [line.split() for line in out.splitlines() if re.match(r"\s+[0-9]", line)]
    assert len(rows) == 2, out
    for i, row in enumerate(rows):
        assert float(row[0]) == pytest.approx(1e3 * c["amplitude_m"][i])
        assert f"{c['klingel'][i]:.4f}" == row[1]
        assert f"{c['harmonic'][i]:.4f}" == row[2]


# Ctrl-C stops a long run at once (the run of 600 s would take about 30 s): the GIL is released,
# and the run's progress callback checks Python's signals every 0.1 s.
def test_ctrl_c_interrupts_a_long_run(straight):
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        bogie.simulate(straight.with_values({"end_time_s": 600.0}))
    timer.cancel()
    assert time.monotonic() - t0 < 3.0
    # and the module still works afterwards
    assert bogie.simulate(straight.with_values({"end_time_s": 0.01})).t.shape == (11,)


def test_bad_speed_lists_are_input_errors(straight):
    with pytest.raises(bogie.InputError, match="no speeds to scan"):
        bogie.linear_critical_speed(straight, [])
    with pytest.raises(bogie.InputError, match="increasing"):
        bogie.linear_critical_speed(straight, [120, 110])
