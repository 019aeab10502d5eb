"""Defaults for the command line from ``.fbdcheck.yaml`` or ``[tool.fbdcheck]``.

Found by walking up from the working directory: the first folder holding a
``.fbdcheck.yaml``, or a ``pyproject.toml`` with a ``[tool.fbdcheck]`` table,
gives the defaults; flags on the command line win. Keys (all optional):

    check: exact            # fast | exact | proof
    time_limit: 5           # seconds per equation (0.1 to 86400, as --time-limit)
    budget: 60              # seconds per file, everything included (as --budget)
    seed: "0"               # a string or a whole number (at most 100 characters)
    patterns: ["*.yaml", "*.yml"]   # what lint looks for in folders
    strict: false           # lint: warnings are errors
    format: text            # lint's output format
    disable: [modeline]     # lint checks off for every file

A setting of the wrong kind is a :class:`ConfigError` naming the file, the line
and the column of the setting (``.fbdcheck.yaml:2:13: time_limit must be ...``).
A command resolves its settings once, into a frozen :class:`Settings`:

>>> resolve({"time_limit": 2.0}, Config(values={"check": "fast", "time_limit": 9}))
Settings(mode='fast', time_limit=2.0, budget=60.0, seed='0', patterns=('*.yaml', '*.yml'), \
strict=False, format=None, disable=(), source=None)
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import yaml

MIN_TIME_LIMIT = 0.1  # seconds, the least --time-limit takes
MAX_TIME_LIMIT = 86_400.0  # a day; far beyond it the system's timers overflow
MAX_SEED_LENGTH = 100


class ConfigError(ValueError):
    pass


@dataclass(frozen=True)
class Settings:
    """Every setting of a command, resolved once: the command line, else the
    configuration, else these defaults. ``mode`` is written ``check:`` in the files."""

    mode: str = "exact"
    time_limit: float = 5.0
    budget: float = 60.0
    seed: str = "0"
    patterns: tuple[str, ...] = ("*.yaml", "*.yml")
    strict: bool = False
    format: str | None = None  # lint's output format (None: text, or github in Actions)
    disable: tuple[str, ...] = ()  # lint checks off
    source: str | None = None  # the file the configured settings came from


FIELD_OF = {"check": "mode"}
"""A setting's name in the files → its :class:`Settings` field, where the two differ."""
KEYS = tuple(
    next((k for k, v in FIELD_OF.items() if v == f.name), f.name)
    for f in fields(Settings)
    if f.name != "source"
)


def modes() -> tuple[str, ...]:
    from .verdicts.modes import MODES  # the registry of --check modes

    return tuple(MODES)


def lint_formats() -> tuple[str, ...]:
    from .lint.formats import FORMATS  # the registry of lint's output formats

    return tuple(FORMATS)


def lint_checks() -> tuple[str, ...]:
    from .lint.checks import REGISTRY  # the registry of lint checks

    return tuple(name for name, check in REGISTRY.items() if check.can_disable)


@dataclass
class Config:
    source: str | None = None  # the file the settings came from
    values: dict = field(default_factory=dict)

    def get(self, key: str, default):
        return self.values.get(key, default)


def _shown(value: object) -> str:
    """A value as a message quotes it: short, and a boolean named as one."""
    if isinstance(value, bool):
        return f"{str(value).lower()} (a boolean)"
    text = repr(value)
    return text if len(text) <= 40 else text[:39] + "…"


def _problem(key: str, value: object) -> str | None:
    """What is wrong with one setting's value, or ``None``."""
    if key in ("patterns", "disable"):
        if not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
            return f"{key} must be a list of strings"
        unknown = [v for v in value if v not in lint_checks()] if key == "disable" else []
        if "invalid" in unknown:
            return "disable: the invalid check cannot be disabled (an unreadable file never passes)"
        if unknown:
            return f"disable: no lint check is called {_shown(unknown[0])}; see docs/checks.md"
    elif key == "check":
        if value not in modes():
            return f"check must be one of {', '.join(modes())}, not {_shown(value)}"
    elif key in ("time_limit", "budget"):
        if (
            isinstance(value, bool)  # bool is an int in Python: `true` would be 1 second
            or not isinstance(value, int | float)
            or not (math.isfinite(value) and MIN_TIME_LIMIT <= value <= MAX_TIME_LIMIT)
        ):
            return (
                f"{key} must be a number of seconds from {MIN_TIME_LIMIT:g} to "
                f"{MAX_TIME_LIMIT:g}, not {_shown(value)}"
            )
    elif key == "seed":
        if isinstance(value, bool) or not isinstance(value, str | int):
            return f"seed must be a string or a whole number, not {_shown(value)}"
        # the bit length first: str() of a very long integer raises (Python's digit limit)
        too_long = isinstance(value, int) and value.bit_length() > 4 * MAX_SEED_LENGTH
        if too_long or len(str(value)) > MAX_SEED_LENGTH:
            return f"seed must have at most {MAX_SEED_LENGTH} characters"
    elif key == "strict":
        if not isinstance(value, bool):
            return f"strict must be true or false, not {_shown(value)}"
    elif key == "format":
        if value not in lint_formats():
            return f"format must be one of {', '.join(lint_formats())}, not {_shown(value)}"
    return None


def _validate(values: object, source: str, where: dict[str, str] | None = None) -> dict:
    """The settings, checked; ``where`` gives each key's ``file:line:col`` for errors."""
    if values is None:
        return {}
    if not isinstance(values, dict):
        raise ConfigError(f"{source}: the settings must be a mapping")
    where = where or {}
    for key in values:
        if key not in KEYS:
            raise ConfigError(
                f"{where.get(key, source)}: unknown setting {_shown(key)}; settings are {KEYS}"
            )
    for key in KEYS:
        if key in values and (problem := _problem(key, values[key])) is not None:
            raise ConfigError(f"{where.get(key, source)}: {problem}")
    if "seed" in values:
        values["seed"] = str(values["seed"])
    return values


def _read_yaml(path: Path) -> tuple[object, dict[str, str]]:
    """The settings of a ``.fbdcheck.yaml`` and where each value starts (``file:line:col``).

    Each value is built on its own, so one Python cannot build (an integer past
    Python's int/str digit limit) is a located error too.
    """
    source = str(path)
    loader = yaml.SafeLoader(path.read_text(encoding="utf-8"))
    try:
        root = loader.get_single_node()
        if root is None:
            return None, {}
        if not isinstance(root, yaml.MappingNode):
            mark = root.start_mark
            at = f"{source}:{mark.line + 1}:{mark.column + 1}"
            raise ConfigError(f"{at}: the settings must be a mapping")
        values: dict = {}
        where: dict[str, str] = {}
        for key_node, value_node in root.value:
            mark = value_node.start_mark
            at = f"{source}:{mark.line + 1}:{mark.column + 1}"
            if not isinstance(key_node, yaml.ScalarNode):
                raise ConfigError(f"{at}: a setting's name must be a plain word")
            key = key_node.value
            try:
                values[key] = loader.construct_object(value_node, deep=True)
            except (ValueError, OverflowError):
                raise ConfigError(f"{at}: {key}: the number is too large to read") from None
            where[key] = at
        return values, where
    except yaml.YAMLError as exc:
        raise ConfigError(f"{source}: invalid YAML: {exc}") from None
    finally:
        loader.dispose()


def _toml_places(text: str, source: str) -> dict[str, str]:
    """Where each key of the ``[tool.fbdcheck]`` table is written (``file:line:col``)."""
    places: dict[str, str] = {}
    inside = False
    for number, line in enumerate(text.splitlines(), start=1):
        header = re.match(r"\s*\[\s*([^\]]*?)\s*\]", line)
        if header and not line.lstrip().startswith("[["):
            inside = re.sub(r"\s", "", header.group(1)) == "tool.fbdcheck"
            continue
        entry = re.match(r"(\s*)([A-Za-z0-9_-]+)\s*=", line)
        if inside and entry:
            key = entry.group(2).replace("-", "_")
            places.setdefault(key, f"{source}:{number}:{len(entry.group(1)) + 1}")
    return places


def find_config(start: Path | None = None) -> Config:
    """The settings that apply in ``start`` (default: the working directory)."""
    folder = (start or Path.cwd()).resolve()
    for here in (folder, *folder.parents):
        own = here / ".fbdcheck.yaml"
        if own.is_file():
            values, where = _read_yaml(own)
            return Config(str(own), _validate(values, str(own), where))
        project = here / "pyproject.toml"
        text = project.read_text(encoding="utf-8") if project.is_file() else ""
        if "fbdcheck" in text:  # no [tool.fbdcheck] without the word: not parsed, not ours
            if sys.version_info >= (3, 11):
                import tomllib
            else:  # Python 3.10 (Gradescope's Ubuntu 22.04): the same parser, as tomli
                import tomli as tomllib
            try:
                table = tomllib.loads(text)
            except tomllib.TOMLDecodeError as exc:
                raise ConfigError(f"{project}: {exc}") from None
            settings = table.get("tool", {}).get("fbdcheck")
            if settings is not None:
                if not isinstance(settings, dict):
                    raise ConfigError(f"{project}: [tool.fbdcheck] must be a table")
                values = {k.replace("-", "_"): v for k, v in settings.items()}
                where = _toml_places(text, str(project))
                return Config(str(project), _validate(values, str(project), where))
    return Config()


def resolve(flags: dict[str, object], config: Config | None = None) -> Settings:
    """The settings: each flag given (not ``None``) wins over the configuration
    (:func:`find_config` when ``config`` is not given), which wins over the default."""
    config = find_config() if config is None else config
    configured = {FIELD_OF.get(k, k): v for k, v in config.values.items()}
    chosen = {**configured, **{k: v for k, v in flags.items() if v is not None}}
    for name in ("patterns", "disable"):
        if name in chosen:
            chosen[name] = tuple(chosen[name])
    for name in ("time_limit", "budget"):
        if name in chosen:
            chosen[name] = float(chosen[name])
    return replace(Settings(source=config.source), **chosen)
