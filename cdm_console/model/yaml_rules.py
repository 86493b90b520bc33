"""The YAML rules of every file the project reads (robot files, study specs, uncertainty files,
calibration records, session metadata): YAML 1.2 core scalars, duplicate keys refused, aliases
bounded. Parse failures become one line naming the file, the line and the column.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_FLOAT = re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)"
                    r"|\.(?:nan|NaN|NAN))$")
_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_REPLACED = ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float", "tag:yaml.org,2002:bool",
             "tag:yaml.org,2002:timestamp")  # YAML 1.2 core has no timestamps: a date is text


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml's parser when present (12x faster)
    """Safe YAML with the YAML 1.2 core scalars (1e300 is a number, 1_0 and yes are text), duplicate
    keys refused, and aliases allowed only where they neither recurse nor expand the file past
    `MAX_ENTRIES` (a recursive alias cannot be validated; a nested one can take forever)."""

    def construct_document(self, node: Any) -> Any:
        _check_graph(node)
        return super().construct_document(node)

    def construct_mapping(self, node: Any, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if isinstance(key, (dict, list)):
                raise yaml.MarkedYAMLError(problem="a key must be text or a number", problem_mark=key_node.start_mark)
            if key in seen:
                raise yaml.MarkedYAMLError(problem=f"duplicate key {key!r}", problem_mark=key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


#: Most entries a robot file may expand to (aliases share a node; expanded, a few can nest into billions).
MAX_ENTRIES = 100_000


def _check_graph(root: Any) -> None:
    """Refuse a recursive alias (a node inside itself) and a file that aliases expand beyond `MAX_ENTRIES`."""
    size: dict[int, int] = {}
    on_path: set[int] = set()
    stack: list[tuple[Any, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        children = _children(node)
        if done:
            on_path.discard(id(node))
            size[id(node)] = 1 + sum(size[id(child)] for child in children)
            if size[id(node)] > MAX_ENTRIES:
                raise yaml.MarkedYAMLError(problem=f"expands to more than {MAX_ENTRIES} entries (aliases)",
                                           problem_mark=node.start_mark)
            continue
        if id(node) in on_path:
            raise yaml.MarkedYAMLError(problem="a recursive alias (a node inside itself)", problem_mark=node.start_mark)
        if id(node) in size:
            continue
        on_path.add(id(node))
        stack.append((node, True))
        stack.extend((child, False) for child in children if id(child) not in size)


def _children(node: Any) -> list[Any]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in _REPLACED]
    for first, resolvers in yaml.resolver.Resolver.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", _BOOL, list("tTfF"))
_Loader.add_implicit_resolver("tag:yaml.org,2002:int", _INT, list("-+0123456789"))
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+.0123456789"))
_Loader.add_constructor("tag:yaml.org,2002:bool", lambda loader, node: node.value.lower() == "true")
_Loader.add_constructor("tag:yaml.org,2002:int", lambda loader, node: int(node.value, 0)
                        if node.value[:2] in ("0o", "0x") else int(node.value, 10))
_Loader.add_constructor("tag:yaml.org,2002:float", lambda loader, node: float(
    node.value.lower().replace(".inf", "inf").replace(".nan", "nan")))


def parse_yaml(text: str) -> Any:
    """Parse YAML text with the robot-file rules (see `_Loader`)."""
    return yaml.load(text, Loader=_Loader)  # _Loader is a SafeLoader



def parse_document(text: str, path: Path, error: type[ValueError]) -> dict[str, Any]:
    """The mapping `text` (read from `path`) holds, with the rules above; any failure is one `error` line."""
    try:
        data = parse_yaml(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise error(f"{path}: not valid YAML: {where}{exc.problem or exc.context}") from None
    except (yaml.YAMLError, RecursionError, ValueError) as exc:
        raise error(f"{path}: not valid YAML: {' '.join(str(exc).split())[:200]}") from None
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping at the top level, got {type(data).__name__}")
    return data
