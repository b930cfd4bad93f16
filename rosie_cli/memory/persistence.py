"""Knowledge files: what the agent learned (TCNs and rules), as versioned, sorted JSON.

Read whole and checked against the schema (memory/knowledge_schema.py) before anything is
built or installed: a corrupt, truncated, damaged, too large, too deeply nested or newer file
raises :class:`KnowledgeFileError` naming the file and the bad field, and changes nothing.
Written atomically through memory/knowledge_files.py (which also keeps symlinks and modes),
never with pickle. The same knowledge always serializes to the same bytes, so dumps diff
cleanly.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.knowledge_files import MAX_BYTES, read_bounded, save_target, write_atomically
from rosie_cli.memory.knowledge_schema import (
    Reader,
    at,
    read_edge,
    read_rule,
    read_task,
    rule_to_data,
    unique,
)
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.semantic import Edge
from rosie_cli.tasks.innate.base import AgentVariant

if TYPE_CHECKING:
    from rosie_cli.agent import Agent
    from rosie_cli.tasks.tcn import TaskConceptNetwork

__all__ = ["FORMAT", "MAX_DEPTH", "VERSION", "Knowledge", "check_writable", "load_knowledge",
           "parse_knowledge", "rule_to_data", "save_knowledge"]

FORMAT = "rosie-cli-knowledge"
#: 3: words taught as verbs ("verbs"); versions 1 and 2 files (without them) are read as well.
#: 4: a message's sentence is the fact ``says`` (``sentence`` before; read as ``says``).
#: 5: opportunistic rules ("Whenever ..."); goal nodes may carry ``mode`` and ``composite``
#: 6: the modifiers of ch. 9: goal nodes may be join nodes (``join_of``), loop nodes (``loop``,
#: ``loop_kind``, ``exit``, ``repeat``, ``count``, ``body``, ``open``) or carry ``where``; next
#: edges may test the loop counter (``^loop(R,N)``); subtasks may carry start clauses
#: (``after``, ``at``, ``once``), a repetition (``times``) and end clauses by the clock
#: (``until-time``) or with an object (``until-object``)
VERSION = 6
#: How deeply lists and tables may nest (real files: 9)
MAX_DEPTH = 32


@dataclass
class Knowledge:
    """Learned TCNs (by handle) and learned rules."""

    tasks: dict[str, dict[str, Any]] = field(default_factory=dict)
    rules: list[Rule] = field(default_factory=list)
    agent: str = "normal"
    #: long-term edges of semantic memory (``Permanently remember ...``)
    edges: list[Edge] = field(default_factory=list)
    #: words taught as the verbs of new tasks ("Guide Alice." ... "Yes."): word -> task word
    verbs: dict[str, str] = field(default_factory=dict)

    @classmethod
    def of(cls, agent: Agent) -> Knowledge:
        from rosie_cli.tasks.innate import BY_HANDLE
        from rosie_cli.tasks.innate.base import build_tcn

        tasks = {}
        for handle, tcn in agent.tcns.items():
            data = tcn.to_data()
            innate = BY_HANDLE.get(handle)
            if innate is None or data != build_tcn(innate).to_data():
                tasks[handle] = data
        return cls(tasks, agent.rules.learned(), agent.config.variant.value,
                   agent.edges.all(), dict(agent.verbs))

    def install(self, agent: Agent) -> None:
        from rosie_cli.tasks.tcn import TaskConceptNetwork

        for handle, data in self.tasks.items():
            agent.tcns[handle] = TaskConceptNetwork.from_data(data)
        agent.rules.extend(self.rules)
        for edge in self.edges:
            agent.edges.remember(edge)
        if self.verbs:
            agent.learn_verbs(sorted(self.verbs))

    def tcn(self, handle: str) -> TaskConceptNetwork:
        from rosie_cli.tasks.tcn import TaskConceptNetwork

        return TaskConceptNetwork.from_data(self.tasks[handle])

    def to_data(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "agent": self.agent,
            "tasks": [self.tasks[h] for h in sorted(self.tasks)],
            "rules": [rule_to_data(r) for r in sorted(self.rules, key=lambda r: r.name)],
            "edges": [[e.head, e.label, e.tail] for e in sorted(self.edges)],
            "verbs": dict(sorted(self.verbs.items())),
        }

    def to_json(self) -> str:
        return json.dumps(self.to_data(), indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def save_knowledge(knowledge: Knowledge, path: Path) -> Path:
    """Write atomically (readers see the old file or the new one, never half of one), to a
    symlink's target, keeping the file's mode; the file written."""
    return write_atomically(path, knowledge.to_json())


def check_writable(path: Path) -> None:
    """KnowledgeFileError now if a save to ``path`` could not be done (the folder is missing
    or not writable, the file is read-only or not a regular file, the links loop)."""
    save_target(path)


def load_knowledge(path: Path) -> Knowledge:
    return parse_knowledge(read_bounded(path), str(path))


def parse_knowledge(text: str, source: str = "") -> Knowledge:
    """The knowledge in ``text``, checked whole; KnowledgeFileError at the first bad field."""
    if len(text) > MAX_BYTES:
        raise KnowledgeFileError(f"too large for a knowledge file (over {MAX_BYTES} bytes)",
                                 path=source)
    _check_nesting(text, source)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        problem = "the file ends too early (truncated?)" if error.pos >= len(text.rstrip()) \
            else f"not valid JSON ({error.msg})"
        raise KnowledgeFileError(problem, path=source, line=error.lineno) from None
    except ValueError as error:  # e.g. an integer with more digits than Python converts
        raise KnowledgeFileError(f"not valid JSON ({error})", path=source) from None
    return read_document(data, source)


#: A JSON string (its escapes included), so brackets inside strings are not counted
_STRING = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"', re.DOTALL)
_NOT_BRACKET = re.compile(r"[^\[\]{}]+")


def _check_nesting(text: str, source: str) -> None:
    """Refuse lists and tables nested deeper than MAX_DEPTH before the JSON parser recurses."""
    depth = 0
    for bracket in _NOT_BRACKET.sub("", _STRING.sub("", text)):
        depth += 1 if bracket in "[{" else -1
        if depth > MAX_DEPTH:
            raise KnowledgeFileError(f"lists and tables nest more than {MAX_DEPTH} deep; "
                                     "not a knowledge file rosie_cli wrote", path=source)


def read_document(data: object, source: str) -> Knowledge:
    """Knowledge from the JSON value of a whole file, every field checked first."""
    r = Reader(source)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise r.fail("", "not a rosie_cli knowledge file")
    r.version = _check_version(r, data)
    r.table(data, "", ("format", "version", "tasks", "rules"), ("agent", "edges", "verbs"))
    agent = r.choice(data.get("agent", AgentVariant.NORMAL.value), "agent", AgentVariant)
    tasks = r.list_of(data["tasks"], "tasks", lambda v, w: read_task(r, v, w))
    unique(r, [t["handle"] for t in tasks], "tasks", "handle")
    rules = r.list_of(data["rules"], "rules", lambda v, w: read_rule(r, v, w))
    unique(r, [rule.name for rule in rules], "rules", "name")
    edges = r.list_of(data.get("edges", []), "edges", lambda v, w: read_edge(r, v, w))
    verbs = r.table(data.get("verbs", {}), "verbs", (), None)
    for word, task in verbs.items():
        r.word(word, "verbs")
        r.word(task, at("verbs", word))
    return Knowledge({t["handle"]: t for t in tasks}, rules, agent.value, edges, dict(verbs))


def _check_version(r: Reader, data: dict[str, Any]) -> int:
    if "version" not in data:
        raise r.fail("", "has no format version: not a rosie_cli knowledge file, or a "
                     "damaged one")
    version = data["version"]
    if isinstance(version, bool) or not isinstance(version, int):
        raise r.expected("version", "a whole number", version)
    if version < 1:
        raise r.fail("version", f"format versions start at 1, not {version}")
    if version > VERSION:
        raise r.fail("", f"made by a newer rosie_cli (format version {version}); this one "
                     f"reads versions 1 to {VERSION}")
    return version
