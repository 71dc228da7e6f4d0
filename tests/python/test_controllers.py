"""nhms.controllers and nhms.Controller: the registry, and one controller driven by hand."""

import numpy as np
import pytest

import nhms


def test_registry_names_periods_and_capabilities():
    infos = {c.name: c for c in nhms.controllers()}
    assert list(infos) == ["casc-lugre", "casc", "pi", "bs2", "casc-ff"]
    assert infos["pi"].period == 0.005 and infos["pi"].period_key == "control_period"
    assert infos["bs2"].period_key == "bs2.control_period"
    assert infos["casc-lugre"].sends_desired_pressure and not infos["pi"].sends_desired_pressure


@pytest.mark.parametrize("name", ["pi", "casc-lugre"])
def test_a_controller_alone_replays_its_run(name):
    """Fed the run's own samples, the controller gives the run's commands bit for bit."""
    run = nhms.run(controller=name, duration=2.0)
    trace = run.trace
    assert np.count_nonzero(trace["u"]) > trace["u"].size // 2  # a run that did something
    controller = nhms.Controller(name)
    controller.reset()
    for k in range(trace["t"].size):
        sample = nhms.Sample(t=trace["t"][k], y=trace["y"][k], v=trace["v"][k],
                             p_a=trace["p_a"][k], p_b=trace["p_b"][k], y_r=trace["y_r"][k],
                             dy_r=trace["dy_r"][k], ddy_r=trace["ddy_r"][k])
        u, p_l_desired = controller.update(sample)
        assert u == trace["u"][k] and p_l_desired == trace["p_l_desired"][k], k
    assert controller.state["u"] == trace["u"][-1]


def test_casc_ff_updates_and_resets():
    c = nhms.Controller("casc-ff")
    assert c.name == "casc-ff" and c.period == 0.005
    first = c.update(nhms.Sample(t=0.0, y=0.0, y_r=0.01, p_a=5e6, p_b=5e6))
    assert np.isfinite(first.u) and first.u > 0
    c.update(nhms.Sample(t=0.005, y=0.001, y_r=0.01, p_a=5e6, p_b=5e6))
    c.reset()
    assert c.update(nhms.Sample(t=0.0, y=0.0, y_r=0.01, p_a=5e6, p_b=5e6)) == first


def test_unknown_controller_and_config_are_input_errors(tmp_path):
    with pytest.raises(nhms.InputError, match="unknown controller 'x'"):
        nhms.Controller("x")
    bad = tmp_path / "c.yaml"
    bad.write_text("control_period: [1\n")
    with pytest.raises(nhms.InputError, match="c.yaml"):
        nhms.Controller("pi", bad)
