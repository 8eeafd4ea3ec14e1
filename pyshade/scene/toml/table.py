"""One TOML table being read: typed keys, the model's rule for each field, unknown keys
reported with a did-you-mean."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from ...errors import SceneError, did_you_mean
from ..model.rules import default_of, join, key_of, kind_of, rule_of

T = TypeVar("T")
Parse = Callable[[str, str, Any], T]


class Table:
    """Takes keys, checks them, reports leftovers as unknown."""

    def __init__(self, source: str, prefix: str, data: Any) -> None:
        self.source = source
        self.prefix = prefix
        if not isinstance(data, Mapping):
            raise SceneError(source, prefix or "<top>", f"must be a table, got {kind_of(data)}")
        self.data = dict(data)
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return join(self.prefix, name)

    def has(self, name: str) -> bool:
        return name in self.data

    def get(self, name: str, parse: Parse[T], default: T) -> T:
        """Key ``name`` read by ``parse``, or ``default`` when the table lacks it."""
        self.used.add(name)
        if name not in self.data:
            return default
        return parse(self.source, self.key(name), self.data[name])

    def take(self, cls: type, name: str, default: Any = ...) -> Any:
        """Field ``name`` of model class ``cls``, under its scene-file key and read by the
        rule the field declares; ``default`` defaults to the field's."""
        fallback = default_of(cls, name) if default is ... else default
        return self.get(key_of(cls, name), rule_of(cls, name).parse, fallback)

    def finish(self, allowed_extra: tuple[str, ...] = ()) -> None:
        """Every key was read (or is in ``allowed_extra``); else the first unknown one."""
        known = self.used | set(allowed_extra)
        for name in self.data:
            if name not in known:
                raise SceneError(self.source, self.key(name),
                                 f"unknown key{did_you_mean(name, known)}",
                                 ", ".join(sorted(known)))


def array_of_tables(source: str, key: str, value: Any) -> list[Any]:
    if not isinstance(value, list):
        raise SceneError(source, key, f"must be an array of tables ([[{key}]]), got "
                         f"{kind_of(value)}")
    return value


def raw(source: str, key: str, value: Any) -> Any:
    """The value as the file has it (checked later, by the model's rules)."""
    return value
