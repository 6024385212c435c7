"""The object API against sot-simulator with the SoT: each operation does what the same script
line does, as the coshell shows it."""

import pydoc
import rlcompleter

import numpy as np
import pytest

import sot


@pytest.fixture(scope="module")
def robot(naming, standing_robot):
    return sot.connect(naming, reconnect_timeout=10)


def test_a_signal_reads_as_the_script_get(robot, shell):
    com = robot.dyn.com
    assert com.path == "dyn.com" and com.type == "vector" and not com.is_input
    value = com.value
    assert isinstance(value, np.ndarray) and value.shape == (3,)
    np.testing.assert_allclose(value, shell.read_vector("dyn.com"), atol=5e-3)
    np.testing.assert_allclose(np.asarray(robot.dyn.com), value, atol=5e-3)
    assert 0.6 < robot.dyn.com[2] < 0.9
    assert robot.dyn.rleg.value.shape == (4, 4)  # homogeneous: a 2-D array


def test_commands_and_new_entities_are_those_of_the_script(robot, shell):
    assert "pyChest" not in shell.run_and_read("dyn.opPoints")
    robot.dyn.createOpPoint("pyChest", "CHEST_JOINT1")
    assert "pyChest" in shell.run_and_read("dyn.opPoints")
    assert "pyChest" in dir(robot.dyn) and "JpyChest" in dir(robot.dyn)
    # Two reads, a few ticks apart: the standing robot sways by less than a millimetre.
    np.testing.assert_allclose(robot.dyn.pyChest.value, np.asarray(robot.dyn.pyChest), atol=5e-3)
    assert robot.dyn.JpyChest.value.shape == (6, 36)
    feature = robot.new("FeatureGeneric", "pyFeature")
    assert "pyFeature (FeatureGeneric)" in shell.run_and_read("pool.list")
    robot.plug(robot.dyn.com, feature.errorIN)
    assert "<- dyn.com" in shell.run_and_read("pyFeature.signals")
    robot.new("FeatureGeneric", "pyFeatureDes")
    robot.pyFeatureDes.errorIN = [0, 0, 0.64]
    assert shell.run_and_read("get pyFeatureDes.errorIN").strip() == "[3](0,0,0.64)"
    robot.pyFeature.sdes = robot.pyFeatureDes
    assert shell.run_and_read("get pyFeature.sdes").strip() == "pyFeatureDes"
    robot.unplug(robot.pyFeature.errorIN)
    assert "<- dyn.com" not in shell.run_and_read("pyFeature.signals")


def test_dir_and_completion_list_what_the_server_has(robot):
    assert {"dyn", "sot", "OpenHRP", "pool", "engine"} <= set(dir(robot))
    assert {"push", "control", "display"} <= set(dir(robot.sot))
    completer = rlcompleter.Completer({"robot": robot})
    assert completer.complete("robot.dy", 0) == "robot.dyn"
    assert completer.complete("robot.dyn.createO", 0) == "robot.dyn.createOpPoint("


def test_help_shows_the_servers_help(robot, shell):
    text = pydoc.render_doc(robot.sot, renderer=pydoc.plaintext)
    first_line = shell.run_and_read("sot.help").splitlines()[0]
    assert first_line in text
    assert "push" in text


def test_errors_raise_command_failed_and_leave_the_graph_as_it_was(robot, shell):
    before = shell.run_and_read("pool.list")
    feature = robot.new("FeatureGeneric", "pyChecked")
    feature.errorIN = [1, 2, 3]
    graph = shell.run_and_read("pyChecked.signals")
    with pytest.raises(sot.CommandFailed, match="unknown entity 'nobody'"):
        robot.nobody
    with pytest.raises(sot.CommandFailed, match="no command or signal 'nothing'"):
        feature.nothing
    with pytest.raises(sot.CommandFailed, match="not a finite number"):
        feature.errorIN = [1, float("nan"), 3]
    with pytest.raises(sot.CommandFailed, match="bad matrix literal"):
        feature.jacobianIN = [1, 2, 3]
    with pytest.raises(sot.CommandFailed, match="the types differ"):
        robot.plug(robot.dyn.Jcom, feature.errorIN)
    assert feature.errorIN.value.tolist() == [1, 2, 3]
    assert shell.run_and_read("pyChecked.signals") == graph
    robot.destroy(feature)
    assert shell.run_and_read("pool.list") == before
