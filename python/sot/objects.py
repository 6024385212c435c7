"""Entities and signals as Python objects, each operation one line of the script language.

    robot.dyn.com                      a Signal: .value is a numpy array, and it acts as one
    robot.featureComDes.errorIN = v    set featureComDes.errorIN [3](...)
    robot.plug(robot.dyn.com, robot.featureCom.errorIN)
    robot.dyn.createOpPoint("rleg", 6) dyn.createOpPoint rleg 6 (returns what it printed)
    robot.new("FeatureGeneric", "featureCom")

What exists is asked from the server (``pool.list``, ``E.signals``, ``E.help``) and kept until a
name is not found, or a command of the entity ran (it may have made signals): then asked again.
"""

import numpy as _np

from . import _sot


class UnknownName(_sot.CommandFailed, AttributeError):
    """No entity, signal or command of that name: the server's message. Also an AttributeError,
    so that hasattr() and completion work."""


def _word(value):
    """One word of a script line for a Python value."""
    if isinstance(value, Entity):
        return object.__getattribute__(value, "_name")
    if isinstance(value, Signal):
        return value.path
    return _sot.format_word(value)


class Robot:
    """The graph of one engine: a server's, through the coshell (``sot.connect``), or one in this
    process (``sot.local``). Attributes are its entities."""

    def __init__(self, shell):
        object.__setattr__(self, "shell", shell)
        object.__setattr__(self, "_entities", {})
        object.__setattr__(self, "_names", None)

    # -- lines of the script language ------------------------------------------------------
    def run(self, line):
        """Runs script text (one or more lines); returns what it printed."""
        return self.shell.run_and_read(line)

    def run_file(self, path):
        """``run PATH`` (a file the server can read)."""
        return self.run("run " + _sot.format_word(str(path)))

    def load_plugin(self, name):
        return self.run("loadPlugin " + _sot.format_word(name))

    def new(self, class_name, name):
        """``new CLASS NAME``; returns the entity."""
        self.run(f"new {_sot.format_word(class_name)} {_sot.format_word(name)}")
        object.__setattr__(self, "_names", None)
        return self._entity(name)

    def destroy(self, entity):
        name = _word(entity)
        self.run("destroy " + name)
        self._entities.pop(name, None)
        object.__setattr__(self, "_names", None)

    def plug(self, source, target):
        """``plug SOURCE TARGET``: Signal objects or "E.sig" paths."""
        self.run(f"plug {_word(source)} {_word(target)}")

    def unplug(self, target):
        self.run("unplug " + _word(target))

    def tick(self, count=1):
        """Advances the engine ``count`` ticks (``engine.tick N``: refused while a control loop
        owns the engine, so for ``sot.local()``)."""
        engine = getattr(self.shell, "engine", None)
        if engine is not None:
            engine.tick(count)
        else:
            self.run(f"engine.tick {int(count)}")

    @property
    def time(self):
        """The engine's tick."""
        return int(self.run("engine.time"))

    def entities(self):
        """The names of the entities, as ``pool.list`` has them."""
        names = _sot.entity_names_of(self.run("pool.list"))
        object.__setattr__(self, "_names", set(names))
        return names

    # -- attributes are entities -----------------------------------------------------------
    def _entity(self, name):
        entity = self._entities.get(name)
        if entity is None:
            entity = _make_entity(self, name)
            self._entities[name] = entity
        return entity

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        names = self._names
        if names is None or name not in names:
            names = set(self.entities())
        if name not in names:
            try:
                self.run(name + ".help")
            except _sot.CommandFailed as error:
                raise UnknownName(str(error)) from None
        return self._entity(name)

    def __setattr__(self, name, value):
        raise AttributeError(f"entities are made with robot.new(CLASS, '{name}'), not by assignment")

    def __dir__(self):
        try:
            names = self.entities()
        except _sot.CommandFailed:
            names = []
        return sorted(set(names) | {n for n in type(self).__dict__ if not n.startswith("_")} | {"shell"})

    def __repr__(self):
        return f"sot.Robot({self.shell!r})"


def _make_entity(robot, name):
    """An Entity of a class of its own, whose docstring is the server's help (so ``help()``
    shows it)."""
    text = robot.run(name + ".help")
    cls = type(name, (Entity,), {"__doc__": text, "__module__": "sot"})
    return cls(robot, name)


class Entity:
    """One entity: its signals and commands are attributes (``E.signals``, ``E.help``)."""

    def __init__(self, robot, name):
        object.__setattr__(self, "_robot", robot)
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_signals", None)
        object.__setattr__(self, "_commands", None)

    def _load(self):
        robot = object.__getattribute__(self, "_robot")
        name = object.__getattribute__(self, "_name")
        signals = {s.name: s for s in _sot.signals_of(robot.run(name + ".signals"))}
        commands = set(_sot.command_names_of(robot.run(name + ".help")))
        object.__setattr__(self, "_signals", signals)
        object.__setattr__(self, "_commands", commands)

    def _forget(self):
        object.__setattr__(self, "_signals", None)

    def _lookup(self, attribute):
        """('signal', info) or ('command', None), asking the server again once on a miss."""
        for attempt in range(2):
            if attempt or object.__getattribute__(self, "_signals") is None:
                self._load()
            signals = object.__getattribute__(self, "_signals")
            if attribute in signals:
                return "signal", signals[attribute]
            if attribute in object.__getattribute__(self, "_commands"):
                return "command", None
        robot = object.__getattribute__(self, "_robot")
        name = object.__getattribute__(self, "_name")
        try:
            robot.run(f"help {name}.{_sot.format_word(attribute)}")
        except _sot.CommandFailed as error:
            raise UnknownName(str(error)) from None
        raise UnknownName(f"{name}.{attribute} is neither a signal nor a command")

    def __getattr__(self, attribute):
        if attribute.startswith("__"):
            raise AttributeError(attribute)
        kind, info = self._lookup(attribute)
        robot = object.__getattribute__(self, "_robot")
        if kind == "signal":
            return Signal(robot, self, info)
        return Command(robot, self, attribute)

    def __setattr__(self, attribute, value):
        kind, info = self._lookup(attribute)
        if kind != "signal":
            raise AttributeError(f"{self}.{attribute} is a command: call it, robot.{self}.{attribute}(...)")
        Signal(object.__getattribute__(self, "_robot"), self, info).value = value

    def __dir__(self):
        self._load()
        return sorted(
            set(object.__getattribute__(self, "_signals")) | object.__getattribute__(self, "_commands")
        )

    def __str__(self):
        return object.__getattribute__(self, "_name")

    def __repr__(self):
        return f"<entity {self}>"


class Command:
    """An entity's command: calling it runs ``E.cmd ARGS...`` and returns what it printed."""

    def __init__(self, robot, entity, name):
        self._robot = robot
        self._entity = entity
        self.name = name

    def __call__(self, *args):
        line = " ".join([f"{self._entity}.{self.name}"] + [_word(a) for a in args])
        try:
            return self._robot.run(line)
        finally:
            self._entity._forget()  # it may have made or removed signals

    def __repr__(self):
        return f"<command {self._entity}.{self.name}>"


class Signal:
    """A signal ``E.sig``. ``value`` reads it (``get``) as a float, int, bool, 1-D array (vector)
    or 2-D array (matrix, homogeneous), and sets an input (``set``). It also acts as its value:
    ``numpy.asarray(robot.dyn.com)``, ``robot.dyn.com[2]``, ``robot.dyn.com - target``."""

    def __init__(self, robot, entity, info):
        self._robot = robot
        self.path = f"{entity}.{info.name}"
        self.type = info.type
        self.is_input = info.input

    @property
    def value(self):
        text = self._robot.run("get " + self.path).strip()
        return _sot.parse_literal(self.type, text)

    @value.setter
    def value(self, value):
        if isinstance(value, Signal):
            raise TypeError(f"to read {value.path} into {self.path}, plug it (robot.plug) or assign its .value")
        self._robot.run(f"set {self.path} {_word(value)}")

    def __array__(self, dtype=None, copy=None):
        return _np.asarray(self.value, dtype=dtype)

    def __getitem__(self, index):
        return self.value[index]

    def __len__(self):
        return len(self.value)

    def __iter__(self):
        return iter(self.value)

    def __float__(self):
        return float(self.value)

    def __add__(self, other):
        return self.value + _np.asarray(other)

    def __radd__(self, other):
        return _np.asarray(other) + self.value

    def __sub__(self, other):
        return self.value - _np.asarray(other)

    def __rsub__(self, other):
        return _np.asarray(other) - self.value

    def __mul__(self, other):
        return self.value * _np.asarray(other)

    def __rmul__(self, other):
        return _np.asarray(other) * self.value

    def __truediv__(self, other):
        return self.value / _np.asarray(other)

    def __matmul__(self, other):
        return self.value @ _np.asarray(other)

    def __rmatmul__(self, other):
        return _np.asarray(other) @ self.value

    def __neg__(self):
        return -self.value

    def __repr__(self):
        direction = "input" if self.is_input else "output"
        return f"<{direction} signal {self.path} ({self.type})>"
