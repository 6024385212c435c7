"""sot.Coshell: every operation against sot-simulator with the SoT (HRP-2 standing)."""

import threading
import time

from conftest import Process, binary

import numpy as np
import pytest

import sot


def test_run_and_read_returns_what_the_command_printed(shell):
    assert float(shell.run_and_read("engine.dt")) == pytest.approx(0.005)
    assert "taskRleg" in shell.run_and_read("sot.display")
    assert "dyn (Dynamic)" in shell.run_and_read("pool.list")


def test_run_is_applied_before_a_later_call(shell):
    shell.run("new FeatureGeneric pyRunFeature")
    assert "pyRunFeature (FeatureGeneric)" in shell.run_and_read("pool.list")


def test_read_vector_is_a_numpy_array_of_the_robot(shell):
    com = shell.read_vector("dyn.com")
    assert isinstance(com, np.ndarray) and com.dtype == np.float64 and com.shape == (3,)
    assert 0.6 < com[2] < 0.9  # HRP-2's centre of mass, standing
    state = shell.read_vector("OpenHRP.state")
    assert state.shape == (36,)
    np.testing.assert_allclose(shell.read_vector("dyn.com"), com, atol=5e-3)


def test_an_output_signal_written_from_numpy_is_read_by_the_graph(shell):
    rank = shell.create_output_vector_signal("pyOffset")
    assert shell.create_output_vector_signal("pyOffset") == rank
    shell.write_output_vector_signal(rank, np.array([0.25, -1.5, 3.0]))
    assert shell.run_and_read("get coshell.pyOffset").strip() == "[3](0.25,-1.5,3)"
    shell.write_output_vector_signal(rank, [1, 2])  # any sequence of numbers
    np.testing.assert_array_equal(shell.read_vector("coshell.pyOffset"), [1.0, 2.0])


def test_an_input_signal_plugged_in_the_graph_is_read_as_numpy(shell):
    rank = shell.create_input_vector_signal("pyCom")
    shell.run_and_read("plug dyn.com coshell.pyCom")
    value = shell.read_input_vector_signal(rank)
    assert value.shape == (3,)
    np.testing.assert_allclose(value, shell.read_vector("dyn.com"), atol=5e-3)


def test_watch_samples_at_the_period_asked(shell):
    samples = list(shell.watch("dyn.com", every=0.02, count=10))
    assert len(samples) == 10
    times = [t for t, _ in samples]
    assert times == sorted(times)
    assert times[-1] == pytest.approx(9 * 0.02, abs=0.05)
    assert all(v.shape == (3,) for _, v in samples)


def test_failures_raise_command_failed_with_the_servers_message(shell):
    before = shell.run_and_read("pool.list")
    with pytest.raises(sot.CommandFailed, match="unknown entity 'nope'"):
        shell.run_and_read("nope.signals")
    with pytest.raises(sot.CommandFailed, match="nope"):
        shell.read_vector("nope.x")
    with pytest.raises(sot.CommandFailed, match="not a finite number"):
        shell.run_and_read("set pyRunFeature.errorIN [2](1,nan)")
    with pytest.raises(sot.CommandFailed):
        shell.read_input_vector_signal(999)
    with pytest.raises(ValueError, match="1-D"):
        shell.write_output_vector_signal(0, np.eye(2))
    assert shell.run_and_read("pool.list") == before


def test_a_server_that_is_not_there_is_a_connection_failure(naming, standing_robot):
    absent = sot.Coshell(naming, name="sot/nobody", reconnect_timeout=0.3)
    with pytest.raises(sot.ConnectionFailed, match="sot/nobody"):
        absent.run_and_read("engine.time")


def test_the_gil_is_released_while_a_call_waits(naming, standing_robot):
    absent = sot.Coshell(naming, name="sot/nobody", reconnect_timeout=1.0)
    waiting = threading.Thread(target=lambda: pytest.raises(sot.ConnectionFailed, absent.run_and_read, "engine.time"))
    waiting.start()
    loops = 0
    until = time.monotonic() + 0.5
    while time.monotonic() < until:
        loops += 1
    waiting.join()
    assert loops > 10000  # Python ran beside the call, which waited for 1 s


def test_another_naming_service_in_the_same_process_is_refused(naming, standing_robot):
    with pytest.raises(ValueError, match="one per process"):
        sot.Coshell("127.0.0.1:1")


def test_a_restarted_server_is_found_again(naming, workdir):
    def server():
        return Process([binary("bin/sot-server"), "--naming", naming, "--name", "sot/pyRestart"], workdir, "restart")

    first = server()
    shell = sot.Coshell(naming, name="sot/pyRestart", reconnect_timeout=20)
    shell.run_and_read("loadPlugin sot-core\nnew FeatureGeneric beforeRestart")
    assert "beforeRestart" in shell.run_and_read("pool.list")
    assert shell.reconnections == 0
    assert first.stop() == 0
    second = server()
    try:
        # A new engine: what the first one had is gone, and the client found it by itself.
        assert "beforeRestart" not in shell.run_and_read("pool.list")
        assert shell.reconnections == 1
    finally:
        assert second.stop() == 0
