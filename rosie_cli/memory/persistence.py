"""Knowledge files: what the agent learned (TCNs and rules), as versioned, sorted JSON.

Written atomically (a temporary file in the same folder, then a rename), never with pickle.
Reading a corrupt, truncated or newer file raises :class:`KnowledgeFileError` and changes
nothing. The same knowledge always serializes to the same bytes, so dumps diff cleanly.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.semantic import Edge

if TYPE_CHECKING:
    from rosie_cli.agent import Agent
    from rosie_cli.tasks.tcn import TaskConceptNetwork

FORMAT = "rosie-cli-knowledge"
#: 3: words taught as verbs ("verbs"); version 2 files (without them) are read as well
VERSION = 3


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


def save_knowledge(knowledge: Knowledge, path: Path) -> None:
    """Write atomically: readers see the old file or the new one, never half of one."""
    text = knowledge.to_json()
    folder = path.resolve().parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        handle, temp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temp, path)
    except OSError as error:
        raise KnowledgeFileError(f"cannot write the knowledge file: {error.strerror}",
                                 path=str(path)) from None


def load_knowledge(path: Path) -> Knowledge:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KnowledgeFileError("no such knowledge file", path=str(path)) from None
    except (OSError, UnicodeDecodeError) as error:
        raise KnowledgeFileError(f"cannot read the knowledge file: {error}",
                                 path=str(path)) from None
    return parse_knowledge(text, str(path))


def parse_knowledge(text: str, source: str = "") -> Knowledge:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        problem = "the file ends too early (truncated?)" if error.pos >= len(text.rstrip()) \
            else f"not valid JSON ({error.msg})"
        raise KnowledgeFileError(problem, path=source, line=error.lineno) from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise KnowledgeFileError("not a rosie_cli knowledge file", path=source)
    version = data.get("version")
    if not isinstance(version, int) or version > VERSION:
        raise KnowledgeFileError(
            f"made by a newer rosie_cli (format version {version}); this one reads version "
            f"{VERSION} and older", path=source)
    try:
        tasks = {t["handle"]: t for t in data["tasks"]}
        rules = [rule_from_data(r) for r in data["rules"]]
        agent = str(data.get("agent", "normal"))
        edges = [Edge(str(h), str(label), str(t)) for h, label, t in data.get("edges", [])]
        verbs = {str(w): str(t) for w, t in data.get("verbs", {}).items()}  # version 3
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as error:
        raise KnowledgeFileError(f"the file's contents are damaged ({error!r})",
                                 path=source) from None
    return Knowledge(tasks, rules, agent, edges, verbs)


# ---- rules as JSON ----------------------------------------------------------------------
def _fact(f: Fact) -> list[str]:
    return [f.name, *f.args]


def _unfact(data: list[str]) -> Fact:
    return Fact(str(data[0]), tuple(str(a) for a in data[1:]))


def _condition(c: Condition) -> dict[str, Any]:
    return {"positive": [_fact(f) for f in c.positive],
            "negated": [[_fact(f) for f in conj] for conj in c.negated],
            "distinct": [list(p) for p in c.distinct]}


def _uncondition(data: dict[str, Any]) -> Condition:
    return Condition(tuple(_unfact(f) for f in data.get("positive", [])),
                     tuple(tuple(_unfact(f) for f in conj) for conj in data.get("negated", [])),
                     tuple((str(a), str(b)) for a, b in data.get("distinct", [])))


def _op(op: Op | None) -> dict[str, Any] | None:
    if op is None:
        return None
    return {"task": op.task, "args": [[a.role, a.relation, a.value] for a in op.args]}


def _unop(data: dict[str, Any] | None) -> Op | None:
    if data is None:
        return None
    return Op(str(data["task"]), tuple(Arg(str(r), str(v), str(rel))
                                       for r, rel, v in data["args"]))


def rule_to_data(rule: Rule) -> dict[str, Any]:
    return {
        "kind": rule.kind.value, "name": rule.name, "task": rule.task, "goal": rule.goal,
        "condition": _condition(rule.condition), "op": _op(rule.op),
        "desired": [_fact(f) for f in rule.desired], "next_goal": rule.next_goal,
        "effects": [{"add": [_fact(f) for f in e.add], "delete": [_fact(f) for f in e.delete],
                     "when": _condition(e.when) if e.when is not None else None}
                    for e in rule.effects],
    }


def rule_from_data(data: dict[str, Any]) -> Rule:
    effects = tuple(Effect(tuple(_unfact(f) for f in e["add"]),
                           tuple(_unfact(f) for f in e["delete"]),
                           _uncondition(e["when"]) if e.get("when") else None)
                    for e in data.get("effects", []))
    return Rule(RuleKind(data["kind"]), str(data["name"]), _uncondition(data["condition"]),
                task=data.get("task"), goal=data.get("goal"), op=_unop(data.get("op")),
                desired=tuple(_unfact(f) for f in data.get("desired", [])),
                next_goal=data.get("next_goal"), effects=effects)
