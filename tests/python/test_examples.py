"""The examples, run as a user runs them, against the case study's processes: decision.py walks
HRP-2 to the person and switches to the interaction, as sot-decision does; plot_signals.py
records through watch() and saves a figure. What the robot did is read from the simulator's log."""

import csv
import math
import os
import subprocess
import sys

import pytest

import sot
from conftest import Process, binary, source, start_simulator

WALK_LENGTH = 0.7  # the person at 1.2 m, the robot stopping 0.5 m in front


def example(name, *args, timeout):
    env = dict(os.environ)
    return subprocess.run([sys.executable, source("examples/python/" + name), *args], capture_output=True, text=True,
                          timeout=timeout, env=env)


@pytest.fixture(scope="module")
def case_study(naming, workdir):
    planner = Process([binary("bin/sot-planner"), "--naming", naming], workdir, "planner")
    simulator = start_simulator(naming, workdir, "simulator/scenes/case-study.scene", "scripts/case-study.sot",
                                name="case-study", duration=120)
    yield simulator
    simulator.stop()
    planner.stop()


def test_decision_walks_to_the_person_then_the_interaction_runs(naming, workdir, case_study):
    run = example("decision.py", "--naming", naming, "--person", "1.2,0,180", "--distance", "0.5",
                  "--interaction-script", source("scripts/interact.sot"), timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    lines = run.stdout.splitlines()
    assert [line.split("  ")[1].split(" (")[0] for line in lines] == [
        "STARTING -> PLANNING", "PLANNING -> WALKING", "WALKING -> SWITCHING", "SWITCHING -> INTERACTING"]
    walk_sent = float(lines[1].split()[2])
    walk_over = float(lines[2].split()[2])
    assert walk_sent < 1.0 and walk_over > walk_sent + 3

    shell = sot.Coshell(naming, reconnect_timeout=10)
    assert "taskForceLH" in shell.run_and_read("sot.display")
    assert shell.read_vector("pg.inprocess")[0] == 0

    figure = os.path.join(workdir, "signals.png")
    plot = example("plot_signals.py", "--naming", naming, "--seconds", "2", "--every", "0.05", "--output", figure,
                   timeout=60)
    assert plot.returncode == 0, plot.stdout + plot.stderr
    assert "40 samples" in plot.stdout
    with open(figure, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"

    # The walk as Bullet had it: the waist 0.7 m ahead when decision.py saw it over (later the
    # person pulls the wrists, and the waist gives a little), upright all along.
    assert case_study.stop() == 0, case_study.output()
    with open(os.path.join(workdir, "case-study-trace.csv")) as f:
        rows = list(csv.DictReader(f))
    at_walk_over = min(rows, key=lambda r: abs(float(r["time"]) - walk_over))
    where = f"{run.stdout}the waist at {at_walk_over['base_x']}, {at_walk_over['base_y']} m at {at_walk_over['time']} s"
    assert float(at_walk_over["base_x"]) == pytest.approx(WALK_LENGTH, abs=0.02), where
    assert float(at_walk_over["base_y"]) == pytest.approx(0.0, abs=0.02), where
    assert max(math.hypot(float(r["base_roll"]), float(r["base_pitch"])) for r in rows) < 0.1
