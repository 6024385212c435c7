"""Real processes for the Python package's tests: an omniNames on a free loopback port, the
simulator with the SoT controller, the planner. Each is stopped by its pid at the end."""

import os
import random
import signal
import socket
import subprocess
import tempfile
import time

import pytest

import sot

SOURCE = os.environ["SOT_SOURCE_DIR"]
BINARY = os.environ["SOT_BINARY_DIR"]


def source(path):
    return os.path.join(SOURCE, path)


def binary(path):
    return os.path.join(BINARY, path)


def listening(port):
    with socket.socket() as s:
        s.settimeout(0.2)
        return s.connect_ex(("127.0.0.1", port)) == 0


def free_port():
    """A loopback port nobody listens on, below the kernel's ephemeral range (where the servers'
    own endpoints are bound)."""
    low = 32768
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
            low = int(f.read().split()[0])
    except OSError:
        pass
    for _ in range(100):
        port = random.randint(max(1024, low - 12000), low - 1)
        if not listening(port):
            return port
    raise RuntimeError("no free loopback port")


class Process:
    """A child process whose output goes to a file, stopped by its pid."""

    def __init__(self, args, directory, name):
        self.log_path = os.path.join(directory, name + ".log")
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(args, stdout=self.log, stderr=subprocess.STDOUT)

    def output(self):
        self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def stop(self, sig=signal.SIGTERM, timeout=30):
        if self.process.poll() is None:
            self.process.send_signal(sig)
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.log.close()
        return self.process.returncode


@pytest.fixture(scope="session")
def workdir():
    with tempfile.TemporaryDirectory(prefix="sot-python-test-") as directory:
        yield directory


@pytest.fixture(scope="session")
def naming(workdir):
    """omniNames on a free loopback port: "127.0.0.1:PORT"."""
    port = free_port()
    data = os.path.join(workdir, "naming")
    os.mkdir(data)
    names = Process(
        ["/usr/bin/omniNames", "-start", str(port), "-always", "-datadir", data, "-errlog",
         os.path.join(data, "errors.log"), "-ORBendPoint", f"giop:tcp:127.0.0.1:{port}"],
        workdir, "omniNames")
    deadline = time.monotonic() + 10
    while not listening(port):
        if time.monotonic() > deadline or names.process.poll() is not None:
            raise RuntimeError("omniNames did not start: " + names.output())
        time.sleep(0.05)
    yield f"127.0.0.1:{port}"
    names.stop(signal.SIGKILL)


def start_simulator(naming, workdir, scene, script, name="simulator", duration=600):
    """sot-simulator paced at wall time with the SoT controller, answering the coshell."""
    simulator = Process(
        [binary("bin/sot-simulator"), "--realtime", "--naming", naming, "--scene", source(scene),
         "--duration", str(duration), "--log", os.path.join(workdir, name + "-trace.csv"),
         "--controller", binary("lib/sot-openhrp-controller.so"),
         "--controller-option", "script=" + source(script),
         "--controller-option", "allow-write=" + workdir,
         "--controller-option", "naming=" + naming],
        workdir, name)
    shell = sot.Coshell(naming, reconnect_timeout=30)
    shell.run_and_read("engine.time")
    return simulator


@pytest.fixture(scope="module")
def standing_robot(naming, workdir):
    """HRP-2 standing under the SoT (scripts/hrp2-init.sot)."""
    simulator = start_simulator(naming, workdir, "simulator/scenes/default.scene", "scripts/hrp2-init.sot")
    yield simulator
    assert simulator.stop() == 0, simulator.output()


@pytest.fixture(scope="module")
def shell(naming, standing_robot):
    return sot.Coshell(naming, reconnect_timeout=10)
