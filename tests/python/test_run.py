"""nhms.run: the runs of nhms-run in process, bit for bit, and a controller written in Python."""

import hashlib
import json
import math
import subprocess

import numpy as np
import pytest

import nhms
from python_controller import PlainPi

CONTROLLERS = ["casc-lugre", "casc", "pi", "bs2", "casc-ff"]


def without_wall_times(summary):
    """The JSON but for what the wall clock decides."""
    runs = [{k: v for k, v in r.items() if k not in ("wall_time_s", "realtime_factor")}
            for r in summary["runs"]]
    return {**summary, "runs": runs}


def sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_run_is_nhms_run_bit_for_bit(controller, program, tmp_path):
    csv = tmp_path / "program.csv"
    printed = subprocess.run([program("nhms-run"), "--json", "--controller", controller,
                              "--csv", str(csv)], capture_output=True, text=True, check=True)
    expected = json.loads(printed.stdout)
    result = nhms.run(controller=controller)
    assert without_wall_times(result.json) == without_wall_times(expected)
    assert result.stable == expected["runs"][0]["stable"]
    assert result.figures == expected["runs"][0]["windows"]
    assert result.saturation["u_max_abs"] == expected["runs"][0]["u_max_abs"]
    mine = tmp_path / "package.csv"
    result.to_csv(mine)
    assert sha256(mine) == sha256(csv)  # the trace digest
    # The arrays are the CSV's numbers (written with 17 digits, so read back exactly).
    table = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding="utf-8")
    for name in ("t", "y", "u", "p_l_desired", "error", "theta_hat_0"):
        np.testing.assert_array_equal(result.trace[name], table[name])


def test_set_changes_the_config_as_nhms_run_set_does(program):
    printed = subprocess.run([program("nhms-run"), "--json", "--controller", "pi", "--duration", "2",
                              "--set", "pi.kp=800", "--set", "pi.ki=0"],
                             capture_output=True, text=True, check=True)
    changed = nhms.run(controller="pi", duration=2, set={"pi.kp": 800, "pi.ki": 0})
    assert without_wall_times(changed.json) == without_wall_times(json.loads(printed.stdout))
    assert changed.json["set"] == ["pi.kp=800", "pi.ki=0"]
    shipped = nhms.run(controller="pi", duration=2)
    assert shipped.json["set"] == []
    assert changed.figures != shipped.figures  # the gains reached the controller


def test_windows_duration_and_arrays(program, tmp_path):
    result = nhms.run(controller="pi", duration=3.0, windows=[(0, 1), (1, 3)])
    assert list(result.figures) == ["0-1", "1-3"]
    assert result.trace["t"].size == 600
    np.testing.assert_allclose(result.trace["t"], np.arange(600) * 0.005, rtol=0, atol=1e-12)
    scenario = tmp_path / "steps.csv"
    scenario.write_text("t,r\n0,0\n0.5,0.01\n2,0.01\n")
    from_file = nhms.run(str(scenario), "pi")
    from_arrays = nhms.run(([0, 0.5, 2], [0, 0.01, 0.01]), "pi")
    assert from_arrays.json["scenario"] == "arrays"
    np.testing.assert_array_equal(from_file.trace["y"], from_arrays.trace["y"])
    printed = subprocess.run([program("nhms-run"), "--json", "--controller", "pi",
                              "--scenario", str(scenario)], capture_output=True, text=True,
                             check=True)
    assert (without_wall_times(json.loads(printed.stdout))["runs"]
            == without_wall_times(from_file.json)["runs"])


def test_python_pi_matches_the_cpp_pi():
    cpp = nhms.run(controller="pi")
    gains = nhms.Controller("pi")  # its period, and the config's gains below
    python = nhms.run(controller=PlainPi(kp=400.0, ki=3000.0, u_max=10.0, period=gains.period))
    assert np.max(np.abs(python.trace["y"] - cpp.trace["y"])) <= 1e-9
    assert np.max(np.abs(python.trace["u"] - cpp.trace["u"])) <= 1e-6
    assert python.runs[0].controller == "python-pi"
    np.testing.assert_array_equal(python.trace["z1"], python.trace["y"] - python.trace["y_r"])


def test_callable_and_estimates_in_the_trace():
    seen = []

    def hold(sample):
        seen.append((sample.t, sample.y_r, sample.dy_r))
        return {"u": 0.5, "rho_hat": 2.0, "theta_hat": [1.0, 3.0]}

    result = nhms.run(controller=hold, duration=0.1)
    assert len(seen) == 20 and seen[0][0] == 0.0 and seen[1][0] == pytest.approx(0.005)
    assert np.all(result.trace["u"] == 0.5)
    assert np.all(result.trace["rho_hat"] == 2.0) and np.all(result.trace["theta_hat_1"] == 3.0)


def test_exception_in_a_python_controller_is_a_run_fault_with_its_traceback():
    def failing(sample):
        if sample.t >= 0.5:
            raise ZeroDivisionError("boom")
        return 0.0

    with pytest.raises(nhms.RunFault, match=r"controller failing raised at t=0.5 s: "
                                            r"ZeroDivisionError: boom") as fault:
        nhms.run(controller=failing)
    assert isinstance(fault.value.__cause__, ZeroDivisionError)
    assert fault.value.__cause__.__traceback__ is not None
    assert fault.value.time == pytest.approx(0.5)
    assert set(fault.value.state) >= {"y", "v", "p_a", "p_b", "x_v", "w_v", "z"}


@pytest.mark.parametrize("returned, message", [
    ("volts", "a controller returns u"),
    ({"p_l_desired": 1.0}, "no 'u'"),
    ({"u": 1.0, "speed": 2.0}, "keys other than"),
    (math.nan, "went non-finite"),
])
def test_what_a_python_controller_may_not_return(returned, message):
    with pytest.raises(nhms.RunFault, match=message):
        nhms.run(controller=lambda sample: returned, duration=0.05)


def program_message(program, *args):
    """The one line nhms-run prints with exit 2, less its program name."""
    done = subprocess.run([program("nhms-run"), *args], capture_output=True, text=True)
    assert done.returncode == 2
    line = done.stderr.strip().splitlines()[-1]
    return line.removeprefix("nhms-run: ")


@pytest.mark.parametrize("kwargs, args", [
    ({"controller": "nope"}, ["--controller", "nope"]),
    ({"scenario": "nowhere"}, ["--scenario", "nowhere"]),
    ({"scenario": "setpoint"}, ["--scenario", "setpoint"]),
    ({"windows": "9-1"}, ["--windows", "9-1"]),
    ({"duration": -1.0}, ["--duration", "-1"]),
    ({"controller": "pi", "ideal_inner_loop": True}, ["--controller", "pi", "--ideal-inner-loop"]),
    ({"model": "missing.xml"}, ["--model", "missing.xml"]),
    ({"config": "missing.yaml"}, ["--config", "missing.yaml"]),
    ({"controller": "pi", "set": {"pi.k_p": 500}}, ["--controller", "pi", "--set", "pi.k_p=500"]),
    ({"controller": "pi", "set": {"pi.kp": "x"}}, ["--controller", "pi", "--set", "pi.kp=x"]),
])
def test_bad_input_has_the_programs_message(kwargs, args, program):
    with pytest.raises(nhms.InputError) as error:
        nhms.run(**kwargs)
    assert str(error.value) == program_message(program, *args)


def test_bad_arrays_and_controllers_are_input_errors():
    with pytest.raises(nhms.InputError, match="1-D of one length"):
        nhms.run(([0, 1], [0, 1, 2]), "pi")
    with pytest.raises(nhms.InputError, match="not finite|finite"):
        nhms.run(([0, 1, 2], [0, math.nan, 0]), "pi")
    with pytest.raises(nhms.InputError, match="--controller"):
        nhms.run(controller=42)


def test_several_controllers_and_pandas():
    pandas = pytest.importorskip("pandas")
    result = nhms.run(controller=["pi", "casc"], duration=1.0)
    assert [r.controller for r in result.runs] == ["pi", "casc"]
    with pytest.raises(AttributeError):
        result.trace
    frame = result.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 400
    assert set(frame["controller"]) == {"pi", "casc"}
