"""Validated YAML loading: every error names the file, the line and the key.

PyYAML's node marks carry line numbers; the loader below keeps them on the mappings and
sequences it builds, so a validator deep inside a profile can still say *where* a bad value is.

Example::

    >>> data = load_yaml_text("a: 1\\nb: [x, y]\\n", source="inline")
    >>> data.line_of("b")
    2
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import yaml


class ProfileError(ValueError):
    """A data file is not valid. ``str()`` reads ``file:line: key: problem``."""

    def __init__(self, source: str, line: int | None, key: str, problem: str) -> None:
        self.source = source
        self.line = line
        self.key = key
        self.problem = problem
        where = f"{source}:{line}" if line else source
        super().__init__(f"{where}: {key}: {problem}" if key else f"{where}: {problem}")


class LineDict(dict):
    """A mapping that remembers the source line of each key (1-based)."""

    source: str = "<data>"
    line: int = 0
    key_lines: dict[str, int]

    def line_of(self, key: str) -> int:
        """The line where ``key`` was written, or the mapping's own line."""
        return self.key_lines.get(key, self.line)


class LineList(list):
    """A sequence that remembers the source line of each item (1-based)."""

    source: str = "<data>"
    line: int = 0
    item_lines: list[int]

    def line_of(self, index: int) -> int:
        """The line of item ``index``, or the sequence's own line."""
        return self.item_lines[index] if index < len(self.item_lines) else self.line


_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser is ~10x faster


class _LineLoader(_BaseLoader):  # type: ignore[valid-type, misc]
    """SafeLoader that builds LineDict / LineList with line numbers."""

    source = "<data>"


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> LineDict:
    loader.flatten_mapping(node)
    out = LineDict()
    out.source = loader.source
    out.line = node.start_mark.line + 1
    out.key_lines = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str | int | float | bool) or isinstance(key, bool):
            key = str(key)
        key = str(key)
        if key in out:
            raise ProfileError(loader.source, key_node.start_mark.line + 1, key, "duplicate key")
        out[key] = loader.construct_object(value_node, deep=True)
        out.key_lines[key] = key_node.start_mark.line + 1
    return out


def _construct_sequence(loader: _LineLoader, node: yaml.SequenceNode) -> LineList:
    out = LineList(loader.construct_object(child, deep=True) for child in node.value)
    out.source = loader.source
    out.line = node.start_mark.line + 1
    out.item_lines = [child.start_mark.line + 1 for child in node.value]
    return out


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def load_yaml_text(text: str, source: str = "<data>") -> Any:
    """Parse YAML text into LineDict / LineList values; syntax errors become ProfileError."""
    loader_cls = type("_Loader", (_LineLoader,), {"source": source})
    try:
        return yaml.load(text, Loader=loader_cls)
    except ProfileError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        raise ProfileError(source, line, "", f"not valid YAML: {exc.problem}") from exc
    except yaml.YAMLError as exc:
        raise ProfileError(source, None, "", f"not valid YAML: {exc}") from exc


def load_yaml_file(path: str | Path) -> Any:
    """Read and parse a YAML file; a missing or unreadable file is a ProfileError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise ProfileError(str(path), None, "", "no such file") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise ProfileError(str(path), None, "", f"cannot read: {exc}") from exc
    return load_yaml_text(text, source=str(path))


def load_yaml_mapping(path: str | Path) -> Any:
    """Read a YAML file that must hold something (an empty file is a ProfileError)."""
    data = load_yaml_file(path)
    if data is None:
        raise ProfileError(str(path), None, "", "the file is empty")
    return data


class Fields:
    """Reads the keys of one mapping with type checks, then refuses keys nobody read.

    ``where`` is the dotted key path of the mapping ("members[2]"), used in messages.
    """

    def __init__(self, data: Any, where: str, *, source: str | None = None) -> None:
        if not isinstance(data, dict):
            src = source or getattr(data, "source", "<data>")
            raise ProfileError(src, getattr(data, "line", None), where, "must be a mapping")
        self.data = data
        self.where = where
        self.source = source or getattr(data, "source", "<data>")
        self._seen: set[str] = set()

    def key_path(self, key: str) -> str:
        """The dotted path of ``key`` inside this mapping."""
        return f"{self.where}.{key}" if self.where else key

    def line_of(self, key: str) -> int | None:
        """Line of ``key`` when known."""
        if isinstance(self.data, LineDict):
            return self.data.line_of(key)
        return None

    def error(self, key: str, problem: str) -> ProfileError:
        """A ProfileError located at ``key`` of this mapping."""
        return ProfileError(self.source, self.line_of(key), self.key_path(key), problem)

    def has(self, key: str) -> bool:
        """Whether ``key`` is present (and marks it as read)."""
        self._seen.add(key)
        return key in self.data

    def get(
        self,
        key: str,
        kind: type | tuple[type, ...],
        *,
        required: bool = False,
        default: Any = None,
        check: Callable[[Any], str | None] | None = None,
    ) -> Any:
        """The value of ``key`` if it has type ``kind``; ``check`` returns a problem or None."""
        self._seen.add(key)
        if key not in self.data or (self.data[key] is None and not required):
            if required:
                raise ProfileError(
                    self.source,
                    getattr(self.data, "line", None),
                    self.key_path(key),
                    "is required",
                )
            return default
        value = self.data[key]
        kinds = kind if isinstance(kind, tuple) else (kind,)
        ok = isinstance(value, kinds) and not (isinstance(value, bool) and bool not in kinds)
        if float in kinds and isinstance(value, int) and not isinstance(value, bool):
            ok = True
        if not ok:
            names = " or ".join(_type_name(k) for k in kinds)
            raise self.error(key, f"must be {names}, not {_type_name(type(value))} {value!r}")
        if check is not None:
            problem = check(value)
            if problem:
                raise self.error(key, problem)
        return value

    def strings(self, key: str, *, required: bool = False) -> tuple[str, ...] | None:
        """A list of strings (returned lower-cased and stripped) or None when absent."""
        value = self.get(key, list, required=required)
        if value is None:
            return None
        out = []
        for i, item in enumerate(value):
            if not isinstance(item, str) or not item.strip():
                line = value.line_of(i) if isinstance(value, LineList) else self.line_of(key)
                raise ProfileError(
                    self.source, line, f"{self.key_path(key)}[{i}]", "must be a non-empty string"
                )
            out.append(item.strip().lower())
        return tuple(out)

    def items(self, key: str, *, required: bool = False) -> Iterable[tuple[int, Any, str]]:
        """Yield (index, item, key path) for a list under ``key``."""
        value = self.get(key, list, required=required, default=[])
        for i, item in enumerate(value):
            yield i, item, f"{self.key_path(key)}[{i}]"

    def done(self) -> None:
        """Refuse any key that was not read: a typo must not pass silently."""
        for key in self.data:
            if key not in self._seen:
                raise self.error(key, "unknown key")


def _type_name(kind: type) -> str:
    return {
        str: "a string",
        int: "a whole number",
        float: "a number",
        bool: "true or false",
        list: "a list",
        dict: "a mapping",
        LineDict: "a mapping",
        LineList: "a list",
        type(None): "empty",
    }.get(kind, kind.__name__)
