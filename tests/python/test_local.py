"""sot.local(): the object API over an engine in the Python process."""

import numpy as np
import pytest

import sot


@pytest.fixture
def robot():
    r = sot.local()
    r.load_plugin("sot-core")
    return r


def pinv_solve(J, rate):
    return np.linalg.lstsq(J, rate, rcond=None)[0]


def test_a_two_task_stack_gives_numpys_minimum_norm_hierarchy(robot):
    rng = np.random.default_rng(7)
    n = 7
    J1, J2 = rng.standard_normal((2, n)), rng.standard_normal((3, n))
    e1, e2 = rng.standard_normal(2), rng.standard_normal(3)
    for name, J, e, gain in (("t1", J1, e1, 2.0), ("t2", J2, e2, 0.5)):
        robot.new("FeatureGeneric", "f" + name)
        getattr(robot, "f" + name).errorIN = e
        getattr(robot, "f" + name).jacobianIN = J
        task = robot.new("Task", name)
        task.add(getattr(robot, "f" + name))
        task.controlGain = gain
    sot_entity = robot.new("SOT", "sot")
    sot_entity.resize(n)
    sot_entity.push(robot.t1)
    sot_entity.push(robot.t2)
    robot.tick()
    qdot = robot.sot.control.value

    # Eq. 8-9 by NumPy: q̇1 = J1⁺ ė1*, q̇ = q̇1 + (J2 P1)⁺ (ė2* − J2 q̇1), ė* = −λ e.
    rate1, rate2 = -2.0 * e1, -0.5 * e2
    q1 = pinv_solve(J1, rate1)
    P1 = np.eye(n) - np.linalg.pinv(J1) @ J1
    expected = q1 + pinv_solve(J2 @ P1, rate2 - J2 @ q1)
    np.testing.assert_allclose(qdot, expected, atol=1e-10)
    np.testing.assert_allclose(J1 @ qdot, rate1, atol=1e-10)  # the first task exactly


def test_tick_advances_the_clock(robot):
    start = robot.time
    robot.tick(5)
    assert robot.time == start + 5


def test_values_cross_as_numpy_and_back(robot):
    f = robot.new("FeatureGeneric", "f")
    f.errorIN = [0, 0, 0.64]
    assert robot.run("get f.errorIN").strip() == "[3](0,0,0.64)"
    value = f.errorIN.value
    assert isinstance(value, np.ndarray) and value.tolist() == [0, 0, 0.64]
    f.jacobianIN = np.arange(6.0).reshape(2, 3)
    assert robot.run("get f.jacobianIN").strip() == "[2,3]((0,1,2),(3,4,5))"
    np.testing.assert_array_equal(f.jacobianIN.value, np.arange(6.0).reshape(2, 3))
    np.testing.assert_array_equal(np.asarray(f.errorIN) * 2, [0, 0, 1.28])
    assert f.errorIN[2] == 0.64


def test_bad_values_are_refused_and_change_nothing(robot):
    f = robot.new("FeatureGeneric", "f")
    f.errorIN = [1, 2, 3]
    with pytest.raises(sot.CommandFailed, match="not a finite number"):
        f.errorIN = [1, float("nan"), 3]
    with pytest.raises(sot.CommandFailed, match="bad vector literal"):
        f.errorIN = np.eye(2)
    with pytest.raises(sot.CommandFailed, match="bad matrix literal"):
        f.jacobianIN = [1, 2]
    assert f.errorIN.value.tolist() == [1, 2, 3]
    with pytest.raises(sot.CommandFailed, match="unknown entity 'nope'"):
        robot.nope
    assert not hasattr(robot, "nope")
    with pytest.raises(sot.UnknownName, match="no command or signal 'nope'"):
        f.nope
    with pytest.raises(sot.CommandFailed, match="the types differ"):
        robot.plug(f.jacobianIN, f.errorIN)


def test_a_string_cannot_make_a_second_command(robot):
    f = robot.new("FeatureGeneric", "f")
    with pytest.raises(sot.CommandFailed):
        robot.new("FeatureGeneric", "g\nnew FeatureGeneric h")
    assert "h" not in robot.entities()
    assert "f" in robot.entities()
