"""Validated YAML loading: every error names the file, the line and the key.

PyYAML's node marks carry line numbers; the loader below keeps them on the mappings and
sequences it builds, so a validator deep inside a profile can still say *where* a bad value is.

Example::

    >>> data = load_yaml_text("a: 1\\nb: [x, y]\\n", source="inline")
    >>> data.line_of("b")
    2
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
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


def _construct(loader: _LineLoader, node: yaml.Node, key: str) -> Any:
    """One value; a scalar that cannot be built (a timestamp 2026-13-01) is a ProfileError."""
    try:
        return loader.construct_object(node, deep=True)
    except ProfileError:
        raise
    except yaml.MarkedYAMLError as exc:  # an unknown tag (!!python/object), bad !!binary data
        mark = exc.problem_mark or node.start_mark
        raise ProfileError(loader.source, mark.line + 1, key, f"not valid YAML: {exc.problem}") from exc
    except (ValueError, TypeError, OverflowError) as exc:
        raise ProfileError(loader.source, node.start_mark.line + 1, key, f"not a valid value: {exc}") from exc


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
        out[key] = _construct(loader, value_node, key)
        out.key_lines[key] = key_node.start_mark.line + 1
    return out


def _construct_sequence(loader: _LineLoader, node: yaml.SequenceNode) -> LineList:
    out = LineList(_construct(loader, child, f"[{i}]") for i, child in enumerate(node.value))
    out.source = loader.source
    out.line = node.start_mark.line + 1
    out.item_lines = [child.start_mark.line + 1 for child in node.value]
    return out


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


MAX_DEPTH = 64
"""Deepest nesting of lists and mappings an Arbor file may use (the shipped ones use 5)."""
MAX_FILE_BYTES = 5_000_000
"""Largest data file read (the shipped catalogue is about 30 kB)."""

_NODE_EVENTS = (yaml.ScalarEvent, yaml.MappingStartEvent, yaml.SequenceStartEvent, yaml.AliasEvent)


class _Frame:
    """Where the event scan is inside one mapping or sequence (for key paths in messages)."""

    __slots__ = ("index", "key", "mapping", "want_key")

    def __init__(self, mapping: bool) -> None:
        self.mapping = mapping
        self.want_key = True
        self.key = ""
        self.index = -1


def _path(stack: list[_Frame]) -> str:
    out = ""
    for frame in stack:
        if frame.mapping:
            if frame.key:
                out = f"{out}.{frame.key}" if out else frame.key
        elif frame.index >= 0:
            out = f"{out}[{frame.index}]"
    return out


def _walk(text: str) -> Iterator[tuple[yaml.Event, list[_Frame]]]:
    """PyYAML's events with the stack of mappings and sequences each one is inside."""
    stack: list[_Frame] = []
    for event in yaml.parse(text, Loader=_BaseLoader):
        if isinstance(event, _NODE_EVENTS) and stack:
            frame = stack[-1]
            if frame.mapping:
                if frame.want_key:
                    frame.key = str(event.value) if isinstance(event, yaml.ScalarEvent) else "?"
                frame.want_key = not frame.want_key
            else:
                frame.index += 1
        yield event, stack
        if isinstance(event, yaml.MappingStartEvent | yaml.SequenceStartEvent):
            stack.append(_Frame(isinstance(event, yaml.MappingStartEvent)))
        elif isinstance(event, yaml.MappingEndEvent | yaml.SequenceEndEvent):
            stack.pop()


def _path_at(text: str, line: int, column: int | None = None) -> str:
    """The key path of the node at (``line``, ``column``), or of the last node that starts on
    or before ``line`` when no column is given (best effort: a broken text gives what it can)."""
    path = ""
    try:
        for event, stack in _walk(text):
            if not isinstance(event, _NODE_EVENTS):
                continue
            at = (event.start_mark.line + 1, event.start_mark.column)
            if column is not None and at >= (line, column):
                return _path(stack)
            if at[0] > line:
                break
            path = _path(stack)
    except yaml.YAMLError:
        pass
    return path


_OPEN = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
_CLOSE = (yaml.MappingEndEvent, yaml.SequenceEndEvent)


def _scan(text: str, source: str) -> None:
    """Refuse anchors, aliases, merge keys, deep nesting and extra documents at the event level.

    This runs before anything is composed or constructed, so an alias bomb (a few lines that
    expand to billions of nodes) is refused in microseconds instead of hanging the loader. The
    loop is kept lean (it reads every event of every file); the key path of a problem is
    worked out only once one is found.
    """
    depth = documents = 0
    last_line = 1
    try:
        for event in yaml.parse(text, Loader=_BaseLoader):
            kind = type(event)
            if kind is yaml.ScalarEvent:
                if event.anchor is None and not (event.value == "<<" and not event.style):
                    continue
            elif kind in _OPEN:
                depth += 1
                if event.anchor is None and depth <= MAX_DEPTH:
                    continue
            elif kind in _CLOSE:
                depth -= 1
                continue
            elif kind is yaml.DocumentStartEvent:
                documents += 1
                if documents == 1:
                    continue
            elif kind is not yaml.AliasEvent:
                continue
            last_line = event.start_mark.line + 1
            _refuse(text, source, event)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else last_line
        problem = f"not valid YAML: {exc.problem}"
        if "nesting depth" in str(exc.problem):
            problem = f"nested deeper than {MAX_DEPTH} levels"
        raise ProfileError(source, line, _path_at(text, line), problem) from exc
    except yaml.reader.ReaderError as exc:
        line = text.count("\n", 0, exc.position) + 1
        char = exc.character if isinstance(exc.character, int) else ord(exc.character)
        clean = text[: exc.position] + " " + text[exc.position + 1 :]
        problem = f"not valid YAML: the character U+{char:04X} is not allowed (a control character)"
        raise ProfileError(source, line, _path_at(clean, line), problem) from exc
    except yaml.YAMLError as exc:
        raise ProfileError(source, last_line, _path_at(text, last_line), f"not valid YAML: {exc}") from exc


def _refuse(text: str, source: str, event: yaml.Event) -> None:
    """The ProfileError for an event the scan does not allow."""
    line = event.start_mark.line + 1
    path = _path_at(text, line, event.start_mark.column)
    if isinstance(event, yaml.DocumentStartEvent):
        raise ProfileError(source, line, "", "holds more than one YAML document (---)")
    if isinstance(event, yaml.AliasEvent) or event.anchor is not None:
        raise ProfileError(
            source,
            line,
            path,
            f"YAML anchors and aliases (&{event.anchor}, *{event.anchor}) are not allowed in Arbor "
            "files; write the value out in full",
        )
    if isinstance(event, yaml.ScalarEvent):
        raise ProfileError(source, line, path, "YAML merge keys (<<) are not allowed")
    raise ProfileError(source, line, path, f"nested deeper than {MAX_DEPTH} levels")


def load_yaml_text(text: str, source: str = "<data>") -> Any:
    """Parse YAML text into LineDict / LineList values; every problem becomes a ProfileError.

    Anchors and aliases are refused before anything is built (see :func:`_scan`).
    """
    _scan(text, source)
    loader_cls = type("_Loader", (_LineLoader,), {"source": source})
    try:
        return yaml.load(text, Loader=loader_cls)
    except ProfileError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else 1
        raise ProfileError(source, line, "", f"not valid YAML: {exc.problem}") from exc
    except yaml.YAMLError as exc:
        raise ProfileError(source, 1, "", f"not valid YAML: {exc}") from exc
    except (ValueError, TypeError, OverflowError, RecursionError) as exc:  # e.g. a timestamp 2026-13-01
        raise ProfileError(source, 1, "", f"not a valid value: {exc}") from exc


def load_yaml_file(path: str | Path) -> Any:
    """Read and parse a YAML file; a missing, unreadable or undecodable file is a ProfileError."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ProfileError(str(path), None, "", f"is larger than {MAX_FILE_BYTES // 1_000_000} MB")
        raw = path.read_bytes()
    except FileNotFoundError as exc:
        raise ProfileError(str(path), None, "", "no such file") from exc
    except (OSError, ValueError) as exc:  # ValueError: a NUL in the name
        raise ProfileError(
            str(path), None, "", f"cannot read: {getattr(exc, 'strerror', None) or exc}"
        ) from exc
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        key = _path_at(raw.decode("utf-8", errors="replace"), line)
        raise ProfileError(str(path), line, key, f"is not UTF-8 text (byte {raw[exc.start]:#04x})") from exc
    return load_yaml_text(text, source=str(path))


def file_exists(path: Path) -> bool:
    """Whether a file is there; a name no file system accepts (a NUL, far too long) is not."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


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

    def __init__(self, data: Any, where: str, *, source: str | None = None, line: int | None = None) -> None:
        if not isinstance(data, dict):
            src = source or getattr(data, "source", "<data>")
            raise ProfileError(src, getattr(data, "line", None) or line, where, "must be a mapping")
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
            shown = repr(value) if len(repr(value)) <= 60 else repr(value)[:57] + "..."
            raise self.error(key, f"must be {names}, not {_type_name(type(value))} {shown}")
        if isinstance(value, float) and not math.isfinite(value):
            raise self.error(key, f"must be a finite number, not {value!r}")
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
            if not isinstance(item, dict):
                line = value.line_of(i) if isinstance(value, LineList) else self.line_of(key)
                raise ProfileError(self.source, line, f"{self.key_path(key)}[{i}]", "must be a mapping")
            yield i, item, f"{self.key_path(key)}[{i}]"

    def done(self) -> None:
        """Refuse any key that was not read: a typo must not pass silently."""
        for key in self.data:
            if key not in self._seen:
                raise self.error(key, "unknown key")


def line_of(container: Any, key: Any) -> int | None:
    """The line of ``key`` in a loaded mapping or list; None for plain data built in code."""
    return container.line_of(key) if isinstance(container, LineDict | LineList) else None


def nonempty(value: str) -> str | None:
    """A ``check`` for :meth:`Fields.get`: a name must not be blank."""
    return "must not be empty" if not value.strip() else None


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
