"""Safe YAML reading that remembers the line of every value.

The text is composed into a node tree by a safe loader only (libyaml's
``yaml.CSafeLoader`` when available, else :class:`yaml.SafeLoader`; nothing is ever
constructed by PyYAML beyond plain scalars) and converted to plain Python values here, so
that each value's line is known.
Only the plain YAML types are accepted (mapping, sequence, string, integer, float, boolean,
null); explicit application tags (``!foo``, ``!!python/...``), merge keys (``<<``),
aliases (``*name``), duplicate keys and non-text keys are rejected with a line number.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import yaml

__all__ = ["Doc", "KeyPath", "YamlProblem", "MAX_DEPTH", "MAX_NODES", "MAX_TEXT_CHARS",
           "compose_document", "format_path"]

#: Deepest nesting of mappings and lists accepted (stairkit files need fewer than 8).
MAX_DEPTH = 32
#: Most nodes (values) in one document.
MAX_NODES = 2_000_000
#: Longest document accepted [characters] (a world of 10,000 patches is under 2 M).
MAX_TEXT_CHARS = 32_000_000

#: A key path into the document: mapping keys (str) and sequence indices (int).
KeyPath = tuple[str | int, ...]

_TAG = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_TAG + t for t in ("str", "int", "float", "bool", "null")}
_ALIAS_TAG = "!stairkit/alias"  # marks an alias; no document can produce this node itself


class _AliasMarkingLoader(yaml.SafeLoader):
    """SafeLoader whose composer turns each alias into a marker node with its own mark.

    PyYAML's composer returns the anchored node again for an alias, losing where the alias
    was written; the marker keeps that line so the alias is reported exactly, and no node
    is ever shared (no exponential expansion, no cycles). Only composition is changed:
    nothing is ever constructed by this loader.
    """

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node:
        if self.check_event(yaml.AliasEvent):
            event = self.get_event()
            return yaml.ScalarNode(_ALIAS_TAG, str(event.anchor), event.start_mark,
                                   event.end_mark)
        node: yaml.Node = super().compose_node(parent, index)  # type: ignore[no-untyped-call,unused-ignore]
        return node


class YamlProblem(Exception):
    """A document that is not acceptable YAML; ``line`` is 1-based, ``path`` where it is."""

    def __init__(self, line: int, message: str, path: KeyPath = ()) -> None:
        super().__init__(message)
        self.line = line
        self.message = message
        self.path = path


@dataclass
class Doc:
    """A parsed document: plain values plus the line of every node.

    Attributes:
        data: The document as dicts, lists and scalars.
        lines: Line (1-based) of the value at each key path.
        key_lines: Line of the mapping key at each key path.
    """

    data: Any
    lines: dict[KeyPath, int] = field(default_factory=dict)
    key_lines: dict[KeyPath, int] = field(default_factory=dict)

    def line(self, path: KeyPath) -> int:
        """Line of ``path``'s key if any, else of its value, else of the nearest ancestor."""
        for end in range(len(path), -1, -1):
            sub = path[:end]
            if sub in self.key_lines:
                return self.key_lines[sub]
            if sub in self.lines:
                return self.lines[sub]
        return 1


def format_path(path: KeyPath) -> str:
    """Human form of a key path: ``patches[3].rect.size`` (``(document)`` for the root)."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "(document)"


def _error_line(exc: yaml.YAMLError, text: str) -> int:
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    if mark is not None:
        return int(mark.line) + 1
    position = getattr(exc, "position", None)
    if isinstance(position, int):
        return text.count("\n", 0, position) + 1
    return 1


class _Converter:
    """Node tree to plain values, recording lines and rejecting non-plain YAML."""

    def __init__(self, detect_shared: bool = False) -> None:
        self.doc = Doc(data=None)
        self._seen: set[int] | None = set() if detect_shared else None
        self._constructor = yaml.SafeLoader("")

    def convert(self, node: yaml.Node, path: KeyPath) -> Any:
        """Plain value of ``node`` at key path ``path``, recording its line."""
        line = node.start_mark.line + 1
        if node.tag == _ALIAS_TAG:
            raise YamlProblem(line, "expected no anchors or aliases (&name, *name); "
                              "write the value out", path)
        if self._seen is not None:
            if id(node) in self._seen:
                raise _SharedNode
            self._seen.add(id(node))
        self.doc.lines[path] = line
        if isinstance(node, yaml.MappingNode):
            return self._mapping(node, path, line)
        if isinstance(node, yaml.SequenceNode):
            if node.tag != _TAG + "seq":
                raise YamlProblem(line, f"expected a plain list, the tag {node.tag!r} is not "
                                  "supported", path)
            return [self.convert(item, path + (i,)) for i, item in enumerate(node.value)]
        return self._scalar(node, line, path)

    def _mapping(self, node: yaml.MappingNode, path: KeyPath, line: int) -> dict[str, Any]:
        if node.tag != _TAG + "map":
            raise YamlProblem(line, f"expected a plain mapping, the tag {node.tag!r} is not "
                              "supported", path)
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            key_line = key_node.start_mark.line + 1
            if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == _TAG + "merge":
                raise YamlProblem(key_line, "expected a plain key (no '<<' merge keys, no lists "
                                  "or mappings as keys)", path)
            key = self._scalar(key_node, key_line, path)
            if not isinstance(key, str):
                raise YamlProblem(key_line, f"expected keys that are names, got {key!r}", path)
            if key in out:
                first = self.doc.key_lines[path + (key,)]
                raise YamlProblem(key_line, f"expected each key once, {key!r} is already given "
                                  f"on line {first}", path + (key,))
            self.doc.key_lines[path + (key,)] = key_line
            out[key] = self.convert(value_node, path + (key,))
        return out

    def _scalar(self, node: yaml.Node, line: int, path: KeyPath) -> Any:
        if not isinstance(node, yaml.ScalarNode):
            raise YamlProblem(line, "expected a plain value", path)
        if node.tag == _TAG + "timestamp":
            return str(node.value)
        if node.tag == _ALIAS_TAG:
            raise YamlProblem(line, "expected no anchors or aliases (&name, *name); "
                              "write the value out", path)
        if node.tag not in _SCALAR_TAGS:
            raise YamlProblem(line, f"expected a plain string, number, boolean or null; the "
                              f"tag {node.tag!r} is not supported", path)
        try:
            return self._constructor.construct_object(node)
        except (ValueError, TypeError, OverflowError, yaml.YAMLError) as exc:
            raise YamlProblem(line, f"cannot read the value {node.value!r}", path) from exc


def compose_document(text: str) -> Doc:
    """Parse one YAML document into plain values with line numbers.

    The fast path composes with libyaml (``yaml.CSafeLoader``) when PyYAML has it. A
    document that fails there, or that shares a node (an alias), is composed again with
    the pure-Python :class:`_AliasMarkingLoader`, whose messages and alias lines are exact.

    Args:
        text: The document text.

    Returns:
        The :class:`Doc`.

    Raises:
        YamlProblem: On a YAML syntax error, several documents, an empty document, or a
            construct listed in the module docstring.
    """
    _prescan(text)
    fast_loader = getattr(yaml, "CSafeLoader", None)
    if fast_loader is not None:
        try:
            return _convert_root(yaml.compose(text, Loader=fast_loader), shared_ok=False)
        except YamlProblem:
            raise
        except Exception:  # noqa: BLE001 - any libyaml failure: the Python loader decides
            pass
    try:
        root = yaml.compose(text, Loader=_AliasMarkingLoader)
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise YamlProblem(_error_line(exc, text), f"expected valid YAML ({problem})") from exc
    except RecursionError as exc:
        raise YamlProblem(1, "expected valid YAML (nesting too deep)") from exc
    return _convert_root(root, shared_ok=True)


def _line(event: yaml.Event) -> int:
    mark = event.start_mark
    return 1 if mark is None else int(mark.line) + 1


def _prescan(text: str) -> None:
    """Refuse, before any node is built, a document too long, too deep or too large.

    The event stream of the parser is flat (no recursion), so a nesting of any depth is
    measured safely here; composing it would recurse once per level (and libyaml's
    composer overflows the C stack). A syntax error stops the scan: composing reports it
    with its exact message. Aliases are reported by the composer below with their key.
    """
    if len(text) > MAX_TEXT_CHARS:
        raise YamlProblem(1, f"expected a document of at most {MAX_TEXT_CHARS} characters, "
                          f"got {len(text)}")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:  # a lone surrogate: libyaml cannot take the text
        raise YamlProblem(text.count("\n", 0, exc.start) + 1,
                          "expected UTF-8 text (a lone surrogate cannot be encoded)") from exc
    depth = nodes = 0
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    try:
        for event in yaml.parse(text, Loader=loader):
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    raise YamlProblem(_line(event), f"expected lists and mappings "
                                      f"nested at most {MAX_DEPTH} deep")
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
            if isinstance(event, yaml.NodeEvent):
                nodes += 1
                if nodes > MAX_NODES:
                    raise YamlProblem(_line(event),
                                      f"expected at most {MAX_NODES} values in the document")
    except yaml.YAMLError:
        return


class _SharedNode(Exception):
    """A node reached twice: the document uses an alias."""


def _convert_root(root: yaml.Node | None, shared_ok: bool) -> Doc:
    if root is None:
        raise YamlProblem(1, "expected a mapping of world keys, got an empty document")
    converter = _Converter(detect_shared=not shared_ok)
    try:
        converter.doc.data = converter.convert(root, ())
    except RecursionError as exc:
        if not shared_ok:
            raise _SharedNode from exc
        raise YamlProblem(1, "expected valid YAML (nesting too deep)") from exc
    return converter.doc
