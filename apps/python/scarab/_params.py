"""A scenario's parameters as attributes.

``s.world.ball_params.mass_kg`` reads and sets the field
``world.ball_params.mass_kg`` through ``Scenario.__getitem__`` and
``Scenario.set`` (the checks of ``--set``: ConfigError names the field and
its range). Each section is a class whose properties carry the field's
kind, unit and allowed range as their docstrings, from ``Scenario.fields()``
(the list the YAML reader checks against), so ``help(s.controller.roc)``
lists them. Nothing here decides a value.
"""


def _describe(field):
    """A field's docstring: its key, kind, unit and allowed values."""
    kind = field["kind"]
    unit = f" ({field['unit']})" if field.get("unit") else ""
    if kind == "integer":
        allowed = f"{int(field['min'])} to {int(field['max'])}"
    elif kind == "number":
        allowed = f"{field['min']:g} to {field['max']:g}"
    elif kind == "vector":
        allowed = f"each element {field['min']:g} to {field['max']:g}"
    elif kind == "choice":
        allowed = ", ".join(field["choices"])
    elif kind == "boolean":
        allowed = "True, False"
    else:
        allowed = "any text"
    return f"{field['key']}: {kind}{unit}; allowed: {allowed}"


def _split(fields, key):
    """The fields directly under `key` ("" for the top), and its sub-sections."""
    prefix = f"{key}." if key else ""
    leaves, sections = {}, []
    for field in fields:
        if not field["key"].startswith(prefix):
            continue
        head, dot, _ = field["key"][len(prefix):].partition(".")
        if dot:
            if head not in sections:
                sections.append(head)
        else:
            leaves[head] = field
    return leaves, sections


def _field_property(key, field):
    return property(lambda self: self._scenario[key],
                    lambda self, value: self._scenario.set(key, value),
                    doc=_describe(field))


def _section_property(key):
    return property(lambda self: _section(self._scenario, key),
                    doc=f"{key}: a section (its fields are attributes)")


_classes = {}


def _section(scenario, key):
    leaves, sections = _split(scenario.fields(f"{key}."), key)
    signature = (key, tuple(leaves), tuple(sections))
    cls = _classes.get(signature)
    if cls is None:
        attrs = {"__slots__": (), "_names": frozenset(leaves) | frozenset(sections)}
        attrs.update({name: _field_property(f"{key}.{name}", f) for name, f in leaves.items()})
        attrs.update({name: _section_property(f"{key}.{name}") for name in sections})
        lines = [_describe(f) for f in leaves.values()] + [f"{key}.{name}: a section" for name in sections]
        attrs["__doc__"] = f"The scenario's {key}:\n  " + "\n  ".join(lines)
        cls = type(f"Section_{key.replace('.', '_')}", (Section,), attrs)
        _classes[signature] = cls
    return cls(scenario, key)


class Section:
    """A part of a Scenario ("world", "controller.roc", "robot.legs.L1"):
    its fields and sub-sections are attributes; setting one is
    ``scenario.set(key, value)``. A view: it reads the scenario each time."""

    __slots__ = ("_scenario", "_key")
    _names = frozenset()

    def __init__(self, scenario, key):
        object.__setattr__(self, "_scenario", scenario)
        object.__setattr__(self, "_key", key)

    def __setattr__(self, name, value):
        if name not in self._names:
            raise AttributeError(f"{self._key} has no field '{name}' (allowed: {', '.join(sorted(self._names))})")
        object.__setattr__(self, name, value)

    def __getattr__(self, name):  # only for names the class does not have
        raise AttributeError(f"{self._key} has no field '{name}' (allowed: {', '.join(sorted(self._names))})")

    def __dir__(self):
        return sorted(self._names)

    def to_dict(self):
        """This section's values as a dict (the resolved scenario's part)."""
        return self._scenario[self._key]

    def __repr__(self):
        return f"<scarab.Section {self._key}: {', '.join(sorted(self._names))}>"


def install(scenario_class):
    """The top level's sections (world, controller, trial, robot) and fields
    (task, seed, ...) as properties of Scenario."""
    leaves, sections = _split(scenario_class().fields(), "")
    for name, field in leaves.items():
        setattr(scenario_class, name, property(lambda self, key=name: self[key],
                                               lambda self, value, key=name: self.set(key, value),
                                               doc=_describe(field)))
    for name in sections:
        setattr(scenario_class, name, property(lambda self, key=name: _section(self, key),
                                               doc=f"{name}: a section (its fields are attributes)"))
