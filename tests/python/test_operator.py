"""The operator's signal in the law while HRP-2 walks with compliant arms (the paper's
telepresence set-up): examples/python/operator.py writes a 5 cm vertical sinusoid of the hands at
50 Hz over CORBA into coshell.handOffset (forward and back), plugged into both force tasks' offset, while the robot
walks 4 x 0.15 m under scripts/walk-with-person.sot; then it is killed mid-walk. What the robot did
is read from the simulator's log (sot-trace-kinematics: the wrists and the waist from the
simulated joints and waist pose)."""

import csv
import math
import os
import signal
import subprocess
import sys
import time

import numpy
import pytest

import sot
from conftest import binary, source, start_simulator

AMPLITUDE, PERIOD = 0.05, 2.0  # forward and back: up, down or sideways an arm soon meets a joint limit
FOUR_STEPS = "0 -0.095 0 0.15 0.19 0 0.15 -0.19 0 0.15 0.19 0 0.15 -0.19 0"


@pytest.fixture(scope="module")
def robot(naming, workdir):
    simulator = start_simulator(naming, workdir, "simulator/scenes/default.scene", "scripts/case-study.sot",
                                name="operator", duration=60)
    yield simulator
    simulator.stop()


def robot_time(shell):
    return int(shell.run_and_read("engine.time")) * float(shell.run_and_read("engine.dt"))


def fit_sinusoid(t, z, start):
    """Amplitude and lag (s) of z against sin(2 pi (t - start) / PERIOD), with a linear drift."""
    w = 2 * math.pi / PERIOD
    basis = numpy.column_stack([numpy.sin(w * (t - start)), numpy.cos(w * (t - start)), numpy.ones_like(t), t])
    a, b, _, _ = numpy.linalg.lstsq(basis, z, rcond=None)[0]
    return math.hypot(a, b), -math.atan2(b, a) / w


def test_the_hands_follow_the_operator_while_walking_and_keep_its_last_offset(naming, workdir, robot):
    shell = sot.Coshell(naming, reconnect_timeout=10)
    while robot_time(shell) < 0.5:  # the sensors settled, nobody touching the hands
        time.sleep(0.05)
    shell.run_and_read("taskForce.calibrate\ntaskForceLH.calibrate")
    shell.run_and_read(open(source("scripts/walk-with-person.sot")).read())
    env = dict(os.environ)
    operator = subprocess.Popen(
        [sys.executable, source("examples/python/operator.py"), "--naming", naming, "--amplitude", str(AMPLITUDE),
         "--period", str(PERIOD), "--axis", "x"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    first = operator.stdout.readline()
    assert first.startswith("writing coshell.handOffset from robot time"), first + operator.stdout.read()
    start = float(first.split()[-2])
    shell.run_and_read("pg.parsecmd :stepseq " + FOUR_STEPS)
    while robot_time(shell) < start + 5.0:  # two and a half periods, the walk under way
        time.sleep(0.05)
    operator.send_signal(signal.SIGKILL)
    operator.wait(10)
    killed = robot_time(shell)
    deadline = time.monotonic() + 30
    while shell.read_vector("pg.inprocess")[0] != 0 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert shell.read_vector("pg.inprocess")[0] == 0, "the walk did not end"
    time.sleep(0.5)
    assert robot.stop() == 0, robot.output()

    kinematics = os.path.join(workdir, "operator-frames.csv")
    subprocess.run([binary("bin/sot-trace-kinematics"), "--model", source("models/hrp2/hrp2.urdf"), "--log",
                    os.path.join(workdir, "operator-trace.csv"), "--frame", "rw=RARM_FORCE_SENSOR", "--frame",
                    "lw=LARM_FORCE_SENSOR", "--frame", "rleg=RLEG_LINK5", "--frame", "lleg=LLEG_LINK5", "--frame", "waist=BODY",
                    "--output", kinematics], check=True)
    with open(kinematics) as f:
        rows = list(csv.DictReader(f))
    t = numpy.array([float(r["time"]) for r in rows])
    # How far forward of the waist the hands are, in its frame: what the operator moves, whatever
    # the walk does.
    def forward(row):
        rotation = numpy.array([[float(row[f"waist_{i}_{j}"]) for j in range(3)] for i in range(3)])
        at = numpy.array([float(row[f"waist_{i}_3"]) for i in range(3)])
        hands = [numpy.array([float(row[f"{h}_{i}_3"]) for i in range(3)]) for h in ("rw", "lw")]
        return numpy.mean([(rotation.T @ (hand - at))[0] for hand in hands])

    z = numpy.array([forward(r) for r in rows])

    following = (t > start + 0.5) & (t < killed - 0.1)
    amplitude, lag = fit_sinusoid(t[following], z[following], start)
    print(f"the hands followed {amplitude * 100:.2f} cm of the operator's {AMPLITUDE * 100:.0f} cm, {lag * 1000:.0f} ms "
          f"behind (its writes at 50 Hz, through the coshell to the next tick)")
    assert amplitude == pytest.approx(AMPLITUDE, rel=0.2)
    assert 0 <= lag < 0.2

    # Killed: the last offset stays; once they have made up their lag (the force tasks' tracking
    # gain, 4/s), the hands stay in the waist frame, and the walk goes on to its plan.
    held = (t > killed + 1.0)
    assert numpy.ptp(z[held]) < 0.005, f"the hands moved {numpy.ptp(z[held]):.4f} m after the operator was killed"
    # Both feet side by side 0.6 m ahead of where they started, as pg planned the four steps.
    first_row, final = rows[0], rows[-1]
    for foot in ("rleg", "lleg"):
        moved = (float(final[foot + "_0_3"]) - float(first_row[foot + "_0_3"]),
                 float(final[foot + "_1_3"]) - float(first_row[foot + "_1_3"]))
        assert moved == pytest.approx((0.6, 0.0), abs=0.01), f"{foot} moved {moved}"
