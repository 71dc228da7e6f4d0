"""nhms.Plant: the plant of the shipped model and of the gantry, stepped from Python."""

import math

import numpy as np
import pytest

import nhms


def test_defaults_are_the_shipped_model_at_rest():
    plant = nhms.Plant()
    assert plant.source.endswith("models/nhms.xml")
    assert plant.timestep == 0.00025
    assert plant.control_period == 0.005
    p_s = plant.parameters["supply_pressure"]
    assert p_s.unit == "Pa" and p_s.value == 100e5
    assert plant.parameters["mass"] == nhms.Quantity(41.0, "kg")
    np.testing.assert_array_equal(plant.state, [0, 0, p_s.value / 2, p_s.value / 2, 0, 0, 0])
    assert plant.cylinders == ("",)


def test_step_holds_u_over_whole_periods_and_reset_returns():
    plant = nhms.Plant()
    plant.step(1.0, periods=40)
    assert plant.time == pytest.approx(0.2, abs=1e-12)
    y, v, p_a, p_b, x_v, w_v, z = plant.state
    assert 0 < y < 0.05 and v > 0 and p_a > p_b and x_v > 0
    state = plant.state
    state[0] = 99.0  # a copy: the plant is unchanged
    assert plant.state[0] == y
    plant.reset()
    assert plant.time == 0 and plant.state[0] == 0
    # The same steps again give the same state bit for bit.
    plant.step(1.0, periods=40)
    assert plant.state[0] == y


def test_state_can_be_set():
    plant = nhms.Plant()
    plant.state = [0.01, 0, 6e6, 4e6, 0, 0, 0]
    assert plant.truth()["y"] == 0.01 and plant.truth()["p_a"] == 6e6


def test_overrides_change_parameters():
    plant = nhms.Plant(overrides={"mass": {"factor": 2}, "supply_pressure": 70e5})
    assert plant.parameters["mass"].value == 82.0
    assert plant.parameters["supply_pressure"].value == 70e5


def test_open_loop_matches_steps():
    plant = nhms.Plant()
    out = plant.simulate_open_loop([0.0, 0.1], [2.0, -1.0], duration=0.2)
    assert out["t"].size == 41 and out["t"][-1] == pytest.approx(0.2)
    other = nhms.Plant()
    other.step(2.0, periods=20)
    other.step(-1.0, periods=20)
    assert out["y"][-1] == other.state[0]


def test_several_cylinders_by_name(tmp_path):
    plant = nhms.Plant(nhms._files.model_path(None).replace("nhms.xml", "gantry.xml"))
    assert plant.cylinders == ("x_axis", "z_axis")
    x = plant.cylinder("x_axis")
    assert x.index == 0 and x.parameters["area"].value == 946e-6
    plant.step({"x_axis": 1.0, "z_axis": 0.0}, periods=20)
    assert plant.cylinder("x_axis").state[0] > 0
    with pytest.raises(nhms.InputError, match="no cylinder 'x'"):
        plant.cylinder("x")
    with pytest.raises(nhms.InputError, match="2 cylinders"):
        plant.state
    with pytest.raises(nhms.InputError, match="one voltage each"):
        plant.step([1.0])


@pytest.mark.parametrize("call, message", [
    (lambda p: p.step(math.nan), "valve voltage u must be finite"),
    (lambda p: p.step(1.0, periods=0), "periods must be a whole number"),
    (lambda p: p.step([1.0, 2.0]), "one voltage each"),
    (lambda p: p.simulate_open_loop([0.0, 1.0], [1.0]), "simulate_open_loop"),
    (lambda p: p.simulate_open_loop([1.0, 0.5], [1.0, 1.0]), "increas"),
    (lambda p: setattr(p, "state", [0.0] * 3), "give 7 values"),
    (lambda p: setattr(p, "state", [math.nan] + [0.0] * 6), "finite"),
])
def test_bad_input_is_input_error(call, message):
    with pytest.raises(nhms.InputError, match=message):
        call(nhms.Plant())


def test_missing_model_and_bad_override_are_input_errors(tmp_path):
    with pytest.raises(ValueError, match="nope.xml"):
        nhms.Plant(tmp_path / "nope.xml")
    with pytest.raises(nhms.InputError, match="no_such"):
        nhms.Plant(overrides={"no_such": 1.0})
    with pytest.raises(nhms.InputError, match="factor"):
        nhms.Plant(overrides={"mass": {"twice": 2}})


def test_divergence_is_a_run_fault_with_the_last_finite_state():
    plant = nhms.Plant(overrides={"bulk_modulus": {"factor": 1e6}})
    with pytest.raises(nhms.RunFault) as fault:
        plant.step(10.0, periods=200)
    assert fault.value.time is not None and fault.value.time < 1.0
    assert all(math.isfinite(x) for x in fault.value.state.values())
    assert plant.truth()["t"] == fault.value.state["t"]
