"""Bad input gets a clear error that names the culprit."""

import json

import pytest

from legopt.designs import ROBOTS, get_robot, load_design
from legopt.errors import DesignError, InfeasibleDesignError
from legopt.sim.initial_state import solve_initial_state

V3 = get_robot("dog-v3")


def test_unknown_robot_lists_valid_names():
    with pytest.raises(DesignError) as e:
        get_robot("dog-v9")
    for name in ROBOTS:
        assert name in str(e.value)


def test_unknown_parameter_named():
    with pytest.raises(DesignError, match="unknown parameter.*a9.*valid: a1"):
        V3.vector({"a9": 0.1})


def test_out_of_bounds_named():
    with pytest.raises(DesignError, match=r"a3 = 0.5 m is out of bounds \[0.08, 0.36\]"):
        V3.vector({"a3": 0.5})


def test_upper_loop_cannot_close_names_loop_and_params():
    # a crank and coupler far too short to reach the knee lever from T
    p = V3.vector({"a1": 0.02, "a5": 0.05})
    with pytest.raises(InfeasibleDesignError) as e:
        solve_initial_state(V3, p)
    assert e.value.loop == "HL_upper_five_bar"
    assert "a1" in str(e.value) and "a5" in str(e.value) and "upper_five_bar" in str(e.value)


def test_lower_loop_cannot_close():
    p = V3.vector({"b1": 0.02, "b3": 0.02, "b4": 0.40})
    with pytest.raises(InfeasibleDesignError) as e:
        solve_initial_state(V3, p)
    assert e.value.loop == "HL_lower_four_bar" and "b4" in str(e.value)


def test_foot_too_short():
    p = V3.vector({"a3": 0.36, "b2": 0.36})
    with pytest.raises(InfeasibleDesignError, match="foot segment"):
        solve_initial_state(V3, p)


def test_design_file(tmp_path):
    f = tmp_path / "d.json"
    f.write_text(json.dumps({"robot": "dog-v3", "params": {"a1": 0.07}}))
    d = load_design(V3, f, fixed=("a2", "xi"))
    assert d.params["a1"] == 0.07 and d.params["a3"] == 0.2  # missing → defaults
    assert "a2" not in d.free
    f.write_text(json.dumps({"robot": "dog-v2", "params": {}}))
    with pytest.raises(DesignError, match="is for robot 'dog-v2'"):
        load_design(V3, f)
    f.write_text(json.dumps({"robot": "dog-v3", "parms": {}}))
    with pytest.raises(DesignError, match="unknown key.*parms"):
        load_design(V3, f)
    with pytest.raises(DesignError, match="cannot fix unknown"):
        load_design(V3, None, fixed=("zeta",))
