"""Defaults for the command line from ``.fbdcheck.yaml`` or ``[tool.fbdcheck]``.

Found by walking up from the working directory: the first folder holding a
``.fbdcheck.yaml``, or a ``pyproject.toml`` with a ``[tool.fbdcheck]`` table,
gives the defaults; flags on the command line win. Keys (all optional):

    check: exact            # fast | exact | proof
    time_limit: 5           # seconds per equation
    seed: "0"
    patterns: ["*.yaml", "*.yml"]   # what lint looks for in folders
    strict: false           # lint: warnings are errors
    format: text            # lint's output format
    disable: [modeline]     # lint checks off for every file
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

KEYS = ("check", "time_limit", "seed", "patterns", "strict", "format", "disable")


class ConfigError(ValueError):
    pass


@dataclass
class Config:
    source: str | None = None  # the file the settings came from
    values: dict = field(default_factory=dict)

    def get(self, key: str, default):  # noqa: ANN001, ANN201
        return self.values.get(key, default)


def _validate(values: object, source: str) -> dict:
    if values is None:
        return {}
    if not isinstance(values, dict):
        raise ConfigError(f"{source}: the settings must be a mapping")
    unknown = sorted(set(values) - set(KEYS))
    if unknown:
        raise ConfigError(f"{source}: unknown setting {unknown[0]!r}; settings are {KEYS}")
    for key in ("patterns", "disable"):
        if key in values and not (
            isinstance(values[key], list) and all(isinstance(v, str) for v in values[key])
        ):
            raise ConfigError(f"{source}: {key} must be a list of strings")
    if "check" in values and values["check"] not in ("fast", "exact", "proof"):
        raise ConfigError(f"{source}: check must be fast, exact or proof")
    if "time_limit" in values and not isinstance(values["time_limit"], int | float):
        raise ConfigError(f"{source}: time_limit must be a number of seconds")
    if "seed" in values:
        values["seed"] = str(values["seed"])
    return values


def find_config(start: Path | None = None) -> Config:
    """The settings that apply in ``start`` (default: the working directory)."""
    folder = (start or Path.cwd()).resolve()
    for here in (folder, *folder.parents):
        own = here / ".fbdcheck.yaml"
        if own.is_file():
            try:
                values = yaml.safe_load(own.read_text(encoding="utf-8"))
            except yaml.YAMLError as exc:
                raise ConfigError(f"{own}: invalid YAML: {exc}") from None
            return Config(str(own), _validate(values, str(own)))
        project = here / "pyproject.toml"
        if project.is_file():
            try:
                import tomllib
            except ImportError:  # Python 3.10: no tomllib, so pyproject settings are skipped
                continue
            try:
                table = tomllib.loads(project.read_text(encoding="utf-8"))
            except tomllib.TOMLDecodeError as exc:
                raise ConfigError(f"{project}: {exc}") from None
            settings = table.get("tool", {}).get("fbdcheck")
            if settings is not None:
                values = {k.replace("-", "_"): v for k, v in settings.items()}
                return Config(str(project), _validate(values, str(project)))
    return Config()
