"""Parse YAML into plain data plus the line of every value, rejecting duplicate keys.

A plain YAML loader keeps the last of two equal mapping keys without a word; here that is
an error. Every mapping entry and sequence item gets its 1-based line, keyed by its path
from the document root (the same tuple form as a pydantic error ``loc``), so a validation
error can point at the line that holds the offending value.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any, cast

import yaml

from baton.schemas.yaml_file import alias_overflow

Path_ = tuple[str | int, ...]

_PLAIN_TAGS = frozenset(
    f"tag:yaml.org,2002:{name}" for name in ("map", "seq", "str", "int", "float", "bool", "null")
)

_STR, _BOOL, _FLOAT = ("tag:yaml.org,2002:str", "tag:yaml.org,2002:bool", "tag:yaml.org,2002:float")
_TAG_TYPES: dict[str, type | tuple[type, ...]] = {
    "tag:yaml.org,2002:int": int,
    _FLOAT: (int, float),
    _BOOL: bool,
    "tag:yaml.org,2002:null": type(None),
    "tag:yaml.org,2002:map": (),
    "tag:yaml.org,2002:seq": (),
}
"""What an explicitly tagged plain scalar must read as (a map or seq tag on one: nothing)."""

MAX_NUMBER_DIGITS = 4300
"""Longest number (characters) read: Python's own limit for integers, decimals alike."""

_CORE_NULL = frozenset({"", "~", "null", "Null", "NULL"})
_CORE_BOOL = {
    "true": True,
    "True": True,
    "TRUE": True,
    "false": False,
    "False": False,
    "FALSE": False,
}
_CORE_INT = re.compile(r"[-+]?[0-9]+")
_CORE_OCT = re.compile(r"0o[0-7]+")
_CORE_HEX = re.compile(r"0x[0-9a-fA-F]+")
_CORE_FLOAT = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?")
_CORE_INF = re.compile(r"[-+]?\.(inf|Inf|INF)")
_CORE_NAN = frozenset({".nan", ".NaN", ".NAN"})


def resolve_plain(text: str) -> Any:
    """A plain (unquoted) scalar as YAML 1.2's core schema reads it, whatever tag PyYAML
    (YAML 1.1) gave it. YAML 1.1 reads ``yes``/``no``/``on``/``off`` as booleans, ``010`` as
    octal 8, ``1:30`` as 90 (base 60), ``1_000`` and ``0b1`` as numbers, and ``1e9`` as a
    string; in YAML 1.2, as here, ``010`` is 10, ``1e9`` a number, and the others strings,
    which the database's strict validation then names where a number or a boolean belongs."""
    if text in _CORE_NULL:
        return None
    if text in _CORE_BOOL:
        return _CORE_BOOL[text]
    if _CORE_INT.fullmatch(text):
        return int(text, 10)
    if _CORE_OCT.fullmatch(text):
        return int(text[2:], 8)
    if _CORE_HEX.fullmatch(text):
        return int(text[2:], 16)
    if _CORE_FLOAT.fullmatch(text):
        return float(text)
    if _CORE_INF.fullmatch(text):
        return -math.inf if text.startswith("-") else math.inf
    if text in _CORE_NAN:
        return math.nan
    return text


_Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # type: ignore[assignment]


@dataclass(frozen=True)
class YamlProblem:
    """One problem found while parsing, at a 1-based line."""

    line: int
    path: Path_
    message: str


@dataclass(frozen=True)
class ParsedYaml:
    data: Any
    lines: dict[Path_, int]
    """Line of every mapping entry (its key) and sequence item, by path; ``()`` is the document."""
    problems: list[YamlProblem]


class YamlSyntaxError(Exception):
    """The text is not well-formed YAML; ``line`` is 1-based (0 when unknown)."""

    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


def parse_yaml(text: str) -> ParsedYaml:
    """Parse one YAML document; raises :class:`YamlSyntaxError` for malformed text."""
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
        if root is not None and (overflow := alias_overflow(root)) is not None:
            raise YamlSyntaxError(root.start_mark.line + 1, f"invalid YAML: {overflow}")
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 0
        problem = str(exc.problem or exc)
        raise YamlSyntaxError(line, f"invalid YAML: {problem}{_hint(problem)}") from None
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow, e.g. a NUL
        line = text.count("\n", 0, max(0, exc.position)) + 1
        code = exc.character if isinstance(exc.character, int) else ord(exc.character)
        raise YamlSyntaxError(
            line, f"invalid YAML: character U+{code:04X} is not allowed ({exc.reason})"
        ) from None
    except yaml.YAMLError as exc:
        raise YamlSyntaxError(0, f"invalid YAML: {exc}") from None
    finally:
        loader.dispose()
    if root is None:
        return ParsedYaml(None, {(): 1}, [])
    builder = _Builder(loader, text)
    lines: dict[Path_, int] = {(): root.start_mark.line + 1}
    data = builder.build(root, (), lines)
    return ParsedYaml(data, lines, builder.problems)


_HINTS = {
    "mapping values are not allowed": (
        "; check this line's indentation against the line above, or quote a value that "
        "contains ': '"
    ),
    "did not find expected key": "; check this line's indentation against its siblings",
    "did not find expected '-' indicator": "; a list's items all start with '- ' at one indentation",
}


def _hint(problem: str) -> str:
    return next((h for k, h in _HINTS.items() if k in problem), "")


def _not_allowed(node: yaml.Node) -> str:
    return (
        f"YAML tag {node.tag!r} is not allowed; use plain mappings, lists, strings, numbers, "
        "booleans and null"
    )


def _too_long(node: yaml.Node) -> str:
    return f"invalid value: a number of {len(node.value):,} characters, longer than any field takes"


class _Builder:
    """Turns a composed node tree into Python data, recording lines and problems."""

    def __init__(self, loader: yaml.SafeLoader, text: str) -> None:
        self._loader = loader
        self._text = text
        self._memo: dict[int, Any] = {}
        self.problems: list[YamlProblem] = []

    def build(self, node: yaml.Node, path: Path_, lines: dict[Path_, int]) -> Any:
        memo = self._memo.get(id(node))
        if memo is not None:
            return memo  # an alias: the anchored value again, built once
        if isinstance(node, yaml.ScalarNode) and not node.style:
            value = self._plain(node, path)
        elif node.tag not in _PLAIN_TAGS:
            return self._problem(node, path, _not_allowed(node))
        elif isinstance(node, yaml.MappingNode):
            return self._mapping(node, path, lines)
        elif isinstance(node, yaml.SequenceNode):
            out: list[Any] = []
            self._memo[id(node)] = out
            for i, item in enumerate(node.value):
                lines[(*path, i)] = item.start_mark.line + 1
                out.append(self.build(item, (*path, i), lines))
            return out
        else:
            value = self._scalar(node, path)
        if isinstance(value, float) and not math.isfinite(value):
            self._problem(node, path, f"number must be finite, got {node.value!r}")
        return value

    def _plain(self, node: yaml.ScalarNode, path: Path_) -> Any:
        """A plain scalar by YAML 1.2's core schema: untagged, whatever YAML 1.1 would make
        of it (``2024-05-01``, ``=``, ``<<`` are strings); with an explicit core tag, as the
        tag says (``!!str 0.5`` is the string, an error where a number belongs)."""
        if len(node.value) > MAX_NUMBER_DIGITS and any(
            p.fullmatch(node.value) for p in (_CORE_INT, _CORE_OCT, _CORE_HEX, _CORE_FLOAT)
        ):
            return self._problem(node, path, _too_long(node))
        value: Any
        implicit = self._loader.resolve(yaml.ScalarNode, node.value, (True, False))
        if node.tag == implicit and not self._tag_written(node):
            # no tag written: YAML 1.1's guess, read again as 1.2
            value = resolve_plain(node.value)
        elif node.tag == _STR:
            return node.value
        elif node.tag in _PLAIN_TAGS:
            value = resolve_plain(node.value)
            if not isinstance(value, _TAG_TYPES[node.tag]) or isinstance(value, bool) != (
                node.tag == _BOOL
            ):
                return self._problem(
                    node, path, f"invalid value: {node.value!r} is not a {node.tag}"
                )
            if node.tag == _FLOAT:
                value = float(cast(float, value))
        else:
            return self._problem(node, path, _not_allowed(node))
        return value

    def _tag_written(self, node: yaml.ScalarNode) -> bool:
        """The scalar's tag is written in the text (``!!timestamp 2024-05-01``), not resolved
        from its value (``2024-05-01``: both give the node YAML 1.1's timestamp tag). A plain
        scalar cannot start with ``!`` or ``&``: what does is its properties, an anchor and
        a tag in either order."""
        head = self._text[node.start_mark.index : node.end_mark.index].split(None, 2)[:2]
        for token in head:
            if token.startswith("!"):
                return True
            if not token.startswith("&"):
                return False
        return False

    def _problem(self, node: yaml.Node, path: Path_, message: str) -> None:
        self.problems.append(YamlProblem(node.start_mark.line + 1, path, message))

    def _scalar(self, node: yaml.Node, path: Path_ = ()) -> Any:
        try:
            value = self._loader.construct_object(node, deep=True)
            if isinstance(node, yaml.ScalarNode) and not node.style:
                return resolve_plain(node.value)  # YAML 1.2, as the contract reads numbers
        except yaml.constructor.ConstructorError as exc:
            return self._problem(node, path, f"invalid value: {exc.problem}")
        except ValueError:  # Python reads integers of at most 4300 digits
            return self._problem(node, path, _too_long(node))
        return value

    def _mapping(self, node: yaml.MappingNode, path: Path_, lines: dict[Path_, int]) -> Any:
        out: dict[Any, Any] = {}
        self._memo[id(node)] = out
        first_line: dict[Any, int] = {}
        for key_node, value_node in node.value:
            line = key_node.start_mark.line + 1
            if key_node.tag == "tag:yaml.org,2002:merge":
                self.problems.append(
                    YamlProblem(
                        line, path, "YAML merge keys (<<) are not supported; write the keys out"
                    )
                )
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                self.problems.append(YamlProblem(line, path, "mapping keys must be plain scalars"))
                continue
            key = self._scalar(key_node)
            if not isinstance(key, str):
                self.problems.append(
                    YamlProblem(line, path, f"mapping keys must be strings, got {key_node.value!r}")
                )
                continue
            part = key
            if key in first_line:
                self.problems.append(
                    YamlProblem(
                        line,
                        path,  # the mapping's: the message names the key
                        f"duplicate key {key!r} (first at line {first_line[key]}); "
                        "a key may appear only once in a mapping",
                    )
                )
                continue
            first_line[key] = line
            lines[(*path, part)] = line
            out[key] = self.build(value_node, (*path, part), lines)
        return out
