"""The Stack of Tasks from Python (docs/python.md).

Two levels, as in dynamic-graph-python:

* ``sot.Coshell``: the coshell's operations (``run``, ``run_and_read``, ``read_vector``, the
  vector signals of a client, ``watch``), values as NumPy arrays.
* ``sot.connect()`` and ``sot.local()``: entities and signals as Python objects
  (``robot.dyn.com``, ``robot.featureComDes.errorIN = [0, 0, 0.64]``,
  ``robot.plug(robot.dyn.com, robot.featureCom.errorIN)``), each operation one line of the
  script language, sent through the coshell or run by an engine in this process.

Errors the server reports raise ``sot.CommandFailed`` with its message.
"""

import time as _time

from . import _sot
from ._sot import CommandFailed, ConnectionFailed, PlanningFailed
from .objects import Command, Entity, Robot, Signal, UnknownName

__all__ = [
    "Coshell",
    "Planner",
    "CommandFailed",
    "ConnectionFailed",
    "PlanningFailed",
    "UnknownName",
    "Robot",
    "Entity",
    "Signal",
    "Command",
    "connect",
    "local",
]

DEFAULT_NAMING = "127.0.0.1:2809"


class Coshell(_sot.Coshell):
    """A client of the coshell (SOT_Server_Command), found in the naming service at ``naming``
    ("HOST:PORT") under ``name``. A server that went away is looked for again for
    ``reconnect_timeout`` seconds; a command it may have received before it died is never sent
    twice (that call raises ``ConnectionFailed``, the next one reconnects). The GIL is released
    while a call waits on the network. One naming service per process (the ORB's)."""

    def __init__(self, naming=DEFAULT_NAMING, name="sot/coshell", reconnect_timeout=2.0):
        super().__init__(naming, name, float(reconnect_timeout))
        self.naming = naming

    def watch(self, signal, every=0.05, count=None):
        """Yields ``(seconds since the first sample, numpy array)`` every ``every`` seconds,
        ``count`` times (forever when None), through ``read_vector``: answered from the copy the
        server takes each tick, so watching never makes the control loop wait."""
        if not every > 0:
            raise ValueError("every must be a positive number of seconds")
        start = _time.monotonic()
        taken = 0
        while count is None or taken < count:
            due = start + taken * every
            pause = due - _time.monotonic()
            if pause > 0:
                _time.sleep(pause)
            values = self.read_vector(signal)
            yield _time.monotonic() - start, values
            taken += 1

    def __repr__(self):
        return f"sot.Coshell({self.target})"


class Planner(_sot.Planner):
    """The footstep planner (sot-planner, PathPlanner.idl) in the naming service at ``naming``.
    ``plan_to_person(start, person, distance, first_foot="auto")``, poses as ``(x, y, yaw)`` in
    metres and radians, returns ``{"steps": [(dx, dy, dtheta_degrees), ...], "goal": (x, y, yaw)}``
    in the convention of ``pg.parsecmd :stepseq``; raises ``PlanningFailed`` when it cannot plan."""

    def __init__(self, naming=DEFAULT_NAMING, name="sot/planner"):
        super().__init__(naming, name)


def connect(naming=DEFAULT_NAMING, name="sot/coshell", reconnect_timeout=2.0):
    """The graph of a running server, as objects: every operation is one script line sent
    through the coshell."""
    return Robot(Coshell(naming, name, reconnect_timeout))


class _LocalShell:
    """What Robot needs from a shell, over an engine in this process (no CORBA, no robot)."""

    def __init__(self):
        self.engine = _sot.LocalEngine()

    def run_and_read(self, command):
        return self.engine.run_and_read(command)

    def run(self, command):
        self.engine.run_and_read(command)

    def __repr__(self):
        return "the local engine"


def local():
    """The same object API over an engine in this Python process: build a stack, set signals,
    ``tick()``, read q̇. Plugins load as in sot-shell (``robot.load_plugin("sot-core")``)."""
    return Robot(_LocalShell())
