"""Reading an environment file's fields: the YAML loader, the validator whose
errors name the file and the field, and the limits a file must keep.

The limits keep the work an environment asks for bounded (a horizon of
100,000 would ask for hundreds of GiB) and the numbers where the solver and
the pictures behave; each is named in the error that enforces it.
"""

from __future__ import annotations

import math
import re
import unicodedata
from typing import Any

import yaml


class ConfigError(ValueError):
    """An input file or value is wrong; the message says where and why."""


MAX_FILE_BYTES = 1 << 20
MAX_OBSTACLES = 200
MAX_NAME_CHARS = 64                  # a type name, an alias or the environment's name
MAX_ALIASES = 32                     # per obstacle
MIN_HORIZON, MAX_HORIZON = 2, 100    # one step: the terminal weight keeps the robot from ever starting
MAX_BARRIER_ROWS = 2000              # obstacles x horizon: the largest subproblem
MAX_STEPS = 1000
MAX_COORDINATE = 1000.0              # |position|, goal, margin, goal tolerance [m]
MAX_SPEED = 100.0                    # |start velocity| [m/s]
DT_RANGE = (1e-3, 10.0)              # [s]
MAX_U = 1000.0                       # u_max [m/s^2]
WEIGHT_RANGE = (0.0, 1e6)            # Q, P; R in [MIN_INPUT_WEIGHT, 1e6]
MIN_INPUT_WEIGHT = 1e-6

class _Loader(yaml.SafeLoader):
    """YAML as PyYAML's safe loader reads it, and also: a key given twice in one
    mapping is an error; ``1e308`` (an exponent without a dot, a float in YAML 1.2,
    text in YAML 1.1) is a number; an integer of more than 30 digits is refused
    while it is read."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            first: dict = {}
            for key_node, _ in node.value:
                if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node)
                if key in first:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r:.40} (first at line {first[key] + 1})",
                        key_node.start_mark)
                first[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep)

    def construct_yaml_int(self, node):
        digits = sum(c.isdigit() for c in str(node.value))
        if digits > 4000:
            raise yaml.constructor.ConstructorError(
                None, None, f"a whole number of {digits} digits is too long to read", node.start_mark)
        return super().construct_yaml_int(node)


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."))


class _Validator:
    def __init__(self, source: str):
        self.source = source

    def fail(self, where: str, what: str):
        field_part = f"field '{where}': " if where else ""
        raise ConfigError(f"{self.source}: {field_part}{what}")

    def keys(self, where: str, data: dict, allowed: set, required: tuple):
        for key in data:
            if key not in allowed:
                inside = f" in {where}" if where else ""
                self.fail(
                    f"{where}.{_key(key)}" if where else _key(key),
                    f"unknown key{inside}; expected one of {', '.join(sorted(allowed))}",
                )
        for key in required:
            if key not in data:
                self.fail(f"{where}.{key}" if where else key, "is missing")

    def number(self, where: str, value: Any, positive: bool = False, limit: float | None = None) -> float:
        """A finite number (of magnitude at most ``limit``), compared before it is
        turned into a float, so that a huge integer is an error, not an overflow."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, f"must be a number; got {_kind(value)}")
        if isinstance(value, float) and not math.isfinite(value):
            self.fail(where, f"must be a finite number; got {value}")
        if positive and value <= 0:
            self.fail(where, f"must be positive; got {_kind(value)}")
        if limit is not None and abs(value) > limit:
            bound = f"at most {limit:g}" if positive else f"between {-limit:g} and {limit:g}"
            self.fail(where, f"must be {bound}; got {_kind(value)}")
        if abs(value) > 1e300:
            self.fail(where, f"is too large; got {_kind(value)}")
        return float(value)

    def integer(self, where: str, value: Any, minimum: int, maximum: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            else:
                self.fail(where, f"must be a whole number; got {_kind(value)}")
        if value < minimum:
            self.fail(where, f"must be at least {minimum}; got {_kind(value)}")
        if value > maximum:
            self.fail(where, f"must be at most {maximum}; got {_kind(value)}")
        return value

    def vector(self, where: str, value: Any, length: int, limits=None) -> list[float]:
        if not isinstance(value, (list, tuple)):
            self.fail(where, f"must be a list of {length} numbers; got {_kind(value)}")
        if len(value) != length:
            self.fail(where, f"must have {length} numbers; got {len(value)}")
        if not isinstance(limits, (list, tuple)):
            limits = [limits] * length
        return [self.number(f"{where}[{i}]", x, limit=lim) for i, (x, lim) in enumerate(zip(value, limits))]

    def word(self, where: str, value: Any, what: str) -> str:
        """A name (an obstacle type, the environment's name): text of at most
        MAX_NAME_CHARS characters without control characters, spaces collapsed."""
        if not isinstance(value, str) or not value.strip():
            self.fail(where, f"must be {what}; got {_kind(value)}")
        text = " ".join(value.split())
        if len(text) > MAX_NAME_CHARS:
            self.fail(where, f"must be at most {MAX_NAME_CHARS} characters; got {len(text)}")
        for i, ch in enumerate(text):
            if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Co", "Zl", "Zp"):
                self.fail(where, f"must not hold control characters; got U+{ord(ch):04X} at position {i + 1}")
        return text


def _key(key: Any) -> str:
    """A key as an error names it: at most 40 characters."""
    text = str(key)
    return text if len(text) <= 40 else text[:37] + "..."


def _kind(value: Any, limit: int = 30) -> str:
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"{value!r} (a boolean)"
    if isinstance(value, int) and abs(value) >= 10**15:
        return f"a whole number of {len(str(abs(value)))} digits"
    if isinstance(value, (int, float)):
        return f"{value:g}" if isinstance(value, float) else str(value)
    if isinstance(value, str):
        shown = value if len(value) <= limit else value[: limit - 3] + "..."
        return f"{shown!r} (text)"
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "a mapping"
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
