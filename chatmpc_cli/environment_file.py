"""Environment files: finding one, reading it, and validating it field by field.

A name such as ``A`` (any case) is a shipped file (``environments/A.yaml``);
anything else is a path.  The file is read within a size limit, parsed by the
strict YAML loader of ``fields.py`` and validated into an :class:`Environment`
(``environment.py``); every problem is a :class:`ConfigError` whose message
names the file and the field.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import yaml

from .environment import ControllerConfig, Environment, Obstacle
from .fields import (
    DT_RANGE, MAX_ALIASES, MAX_BARRIER_ROWS, MAX_COORDINATE, MAX_FILE_BYTES, MAX_HORIZON, MAX_OBSTACLES,
    MAX_SPEED, MAX_STEPS, MAX_U, MIN_HORIZON, MIN_INPUT_WEIGHT, WEIGHT_RANGE,
    ConfigError, _key, _kind, _Loader, _Validator,
)
from .files import NotRegularFile, reason
from .inputs import read_input
from .resources import data_path
from .theta import by_type, gamma_problem, update_constant_problem

DEFAULT_GAMMA = 0.4
DEFAULT_UPDATE_CONSTANT = 2.0

_TOP_KEYS = {"name", "start", "goal", "obstacles", "controller", "personalization"}
_REQUIRED = ("start", "goal", "obstacles")
_OBSTACLE_KEYS = {"type", "position", "margin", "aliases"}
_PERSONALIZATION_KEYS = {"gamma0", "update_constant"}


def shipped_environments() -> dict[str, Path]:
    """The environment files that come with ChatMPC, by name (A, B, ...)."""
    folder = data_path("environments")
    return {p.stem: p for p in sorted(folder.glob("*.yaml"))}


def resolve_environment(name_or_path: str | Path) -> Path:
    """Map ``A`` (or ``a``) to the shipped ``environments/A.yaml``; anything else is a path."""
    text = str(name_or_path)
    text_shown = text if len(text) <= 80 else text[:50] + "..." + text[-27:]     # named in errors below
    shipped = shipped_environments()
    by_name = {n.casefold(): p for n, p in shipped.items()}
    try:
        if text.casefold() in by_name and not Path(text).exists():     # a, A, b, B
            return by_name[text.casefold()]
        path = Path(text).expanduser()
        if not path.exists():
            names = ", ".join(shipped) or "none"
            raise ConfigError(f"{text_shown}: no such environment file (shipped environments: {names})")
        if path.is_dir():
            raise ConfigError(f"{text_shown}: is a folder, not an environment file")
    except ConfigError:
        raise
    except (OSError, ValueError, RuntimeError) as exc:    # a name too long, a NUL in it, ~nosuchuser
        why = reason(exc) if isinstance(exc, OSError) else str(exc).rstrip(".")
        raise ConfigError(f"{text_shown}: cannot be used as an environment file ({why})") from None
    return path


def load_environment(name_or_path: str | Path) -> Environment:
    """Read and validate an environment file; raise ConfigError naming file and field."""
    path = resolve_environment(name_or_path)
    try:
        text = read_input(path, MAX_FILE_BYTES, "an environment file").decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a UTF-8 text file") from None
    except NotRegularFile as exc:
        raise ConfigError(str(exc)) from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot be read ({reason(exc)})") from None
    try:
        data = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or "invalid syntax"
        raise ConfigError(f"{path}: malformed YAML{where}: {problem}") from None
    except RecursionError:
        raise ConfigError(f"{path}: nested too deeply to be an environment file") from None
    return parse_environment(data, source=str(path), default_name=path.stem)


def parse_environment(data: Any, source: str = "<memory>", default_name: str = "env") -> Environment:
    """Validate an already-parsed mapping (as from YAML) into an Environment."""
    v = _Validator(source)
    if not isinstance(data, dict):
        v.fail("", f"must be a mapping with keys {', '.join(_REQUIRED)}; got {_kind(data)}")
    v.keys("", data, _TOP_KEYS, _REQUIRED)

    name = data.get("name", default_name)
    if not isinstance(name, (str, int, float)) or isinstance(name, bool) or not str(name).strip():
        v.fail("name", "must be a non-empty string")
    name = v.word("name", str(name), "a non-empty string")
    start = v.vector("start", data["start"], 4, (MAX_COORDINATE,) * 2 + (MAX_SPEED,) * 2)
    goal = v.vector("goal", data["goal"], 2, MAX_COORDINATE)

    raw_obstacles = data["obstacles"]
    if not isinstance(raw_obstacles, list) or not raw_obstacles:
        v.fail("obstacles", f"must be a non-empty list of obstacles; got {_kind(raw_obstacles)}")
    if len(raw_obstacles) > MAX_OBSTACLES:
        v.fail("obstacles", f"at most {MAX_OBSTACLES} obstacles; got {len(raw_obstacles)}")
    obstacles = []
    for j, raw in enumerate(raw_obstacles):
        where = f"obstacles[{j}]"
        if not isinstance(raw, dict):
            v.fail(where, f"must be a mapping with keys type, position, margin; got {_kind(raw)}")
        v.keys(where, raw, _OBSTACLE_KEYS, ("type", "position"))
        otype = v.word(f"{where}.type", raw["type"], "a non-empty word such as vase or toy")
        position = v.vector(f"{where}.position", raw["position"], 2, MAX_COORDINATE)
        margin = v.number(f"{where}.margin", raw.get("margin", 0.5), positive=True, limit=MAX_COORDINATE)
        aliases = _aliases(v, f"{where}.aliases", raw.get("aliases", []))
        obstacles.append(Obstacle(otype, (position[0], position[1]), margin, aliases))
    _check_aliases(v, obstacles)

    controller = _controller(v, data.get("controller"))
    rows = len(obstacles) * controller.horizon
    if rows > MAX_BARRIER_ROWS:
        v.fail("controller.horizon", f"{len(obstacles)} obstacles x horizon {controller.horizon} = {rows} "
               f"barrier rows; at most {MAX_BARRIER_ROWS} (fewer obstacles or a shorter horizon)")
    types = tuple(dict.fromkeys(o.type for o in obstacles))
    gamma0, update_constant = _personalization(v, data.get("personalization"), types)

    for where, point in (("start", start[:2]), ("goal", goal)):
        for j, obstacle in enumerate(obstacles):
            if math.dist(point, obstacle.position) - obstacle.margin <= 0:
                v.fail(
                    where,
                    f"position ({point[0]:g}, {point[1]:g}) lies inside the margin of obstacles[{j}] "
                    f"({obstacle.type} at ({obstacle.position[0]:g}, {obstacle.position[1]:g}), "
                    f"margin {obstacle.margin:g})",
                )
    return Environment(
        name=name,
        start=tuple(start),
        goal=tuple(goal),
        obstacles=tuple(obstacles),
        controller=controller,
        gamma0=gamma0,
        update_constant=update_constant,
        source=source,
    )


def _aliases(v: "_Validator", where: str, raw: Any) -> tuple[str, ...]:
    if not isinstance(raw, list):
        v.fail(where, f"must be a list of words such as [kitty, kitten]; got {_kind(raw)}")
    if len(raw) > MAX_ALIASES:
        v.fail(where, f"at most {MAX_ALIASES} aliases; got {len(raw)}")
    out = [v.word(f"{where}[{i}]", alias, "a non-empty word") for i, alias in enumerate(raw)]
    return tuple(dict.fromkeys(out))


def _check_aliases(v: "_Validator", obstacles: list[Obstacle]) -> None:
    """A name names one type only, whatever its case (as --gamma and /set match it): no two
    types differ in case alone, and an alias is never another type, nor another type's alias."""
    owner: dict[str, str] = {}
    for j, o in enumerate(obstacles):
        other = owner.setdefault(o.type.casefold(), o.type)
        if other != o.type:
            v.fail(f"obstacles[{j}].type", f"{o.type!r} differs from type {other!r} only in case; "
                                           "type names are matched whatever their case, so give them one spelling")
    for j, o in enumerate(obstacles):
        for i, alias in enumerate(o.aliases):
            key = alias.casefold()
            other = owner.setdefault(key, o.type)
            if other != o.type:
                what = "the name of type" if other.casefold() == key else "already an alias of"
                v.fail(f"obstacles[{j}].aliases[{i}]", f"{alias!r} is {what} {other!r}; an alias names one type")


def _controller(v: "_Validator", raw: Any) -> ControllerConfig:
    if raw is None:
        return ControllerConfig()
    if not isinstance(raw, dict):
        v.fail("controller", f"must be a mapping; got {_kind(raw)}")
    defaults = ControllerConfig()
    v.keys("controller", raw, set(defaults.__dataclass_fields__), ())
    values = {}
    for key, default in defaults.__dict__.items():
        where = f"controller.{key}"
        if key not in raw:
            values[key] = default
        elif key in ("Q", "R", "P"):
            vec = v.vector(where, raw[key], len(default), WEIGHT_RANGE[1])
            if any(x < 0 for x in vec):
                v.fail(where, "weights must be non-negative")
            if key == "R" and any(x < MIN_INPUT_WEIGHT for x in vec):
                v.fail(where, f"input weights must be at least {MIN_INPUT_WEIGHT:g}")
            values[key] = tuple(vec)
        else:
            values[key] = _setting(v, key, raw[key])
    return ControllerConfig(**values)


def _setting(v: "_Validator", key: str, value: Any):
    where = f"controller.{key}"
    if key == "horizon":
        if v.integer(where, value, -MAX_HORIZON, MAX_HORIZON) < MIN_HORIZON:     # 0 or -3: the reason below
            v.fail(where, f"must be at least {MIN_HORIZON}: with a horizon of one step the terminal "
                          "weight on velocity keeps the robot from accelerating and it never reaches the goal")
        return int(value)
    if key == "max_steps":
        return v.integer(where, value, 1, MAX_STEPS)
    if key == "dt":
        dt = v.number(where, value, positive=True, limit=DT_RANGE[1])
        if dt < DT_RANGE[0]:
            v.fail(where, f"must be at least {DT_RANGE[0]:g} s; got {dt:g}")
        return dt
    limit = MAX_U if key == "u_max" else MAX_COORDINATE
    return v.number(where, value, positive=True, limit=limit)


def _personalization(v: "_Validator", raw: Any, types: tuple[str, ...]):
    raw = {} if raw is None else raw
    if not isinstance(raw, dict):
        v.fail("personalization", f"must be a mapping; got {_kind(raw)}")
    v.keys("personalization", raw, _PERSONALIZATION_KEYS, ())

    def per_type(key: str, default: float, check) -> dict[str, float]:
        where = f"personalization.{key}"
        value = raw.get(key, default)
        if isinstance(value, dict):
            try:
                value, unknown = by_type(value, types)      # VASE is vase, as --gamma and /set read it
            except ValueError as exc:
                v.fail(where, str(exc))
            if unknown:
                v.fail(f"{where}.{_key(unknown[0])}", f"no obstacle of this type; types are {', '.join(types)}")
            out = {}
            for t in types:
                out[t] = check(f"{where}.{t}", value.get(t, default))
            return out
        number = check(where, value)
        return {t: number for t in types}

    def gamma_check(where, value):
        g = v.number(where, value, positive=True)
        problem = gamma_problem(g)
        if problem:
            v.fail(where, f"gamma {problem}")
        return g

    def d_check(where, value):
        d = value if isinstance(value, float) else v.number(where, value)    # nan and inf: the rule's words
        problem = update_constant_problem(d)
        if problem:
            v.fail(where, f"the update constant d {problem}")
        return d

    return per_type("gamma0", DEFAULT_GAMMA, gamma_check), per_type(
        "update_constant", DEFAULT_UPDATE_CONSTANT, d_check
    )
