"""Dumping learned knowledge as text, and diffing two knowledge files as knowledge changes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.persistence import Knowledge, rule_to_data
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import Edge
from rosie_cli.memory.vocabulary import START_ROLES, TIMES
from rosie_cli.tasks import loops
from rosie_cli.tasks.branches import decision_of
from rosie_cli.tasks.tcn import ANY, START, GoalMode, NodeKind, TaskConceptNetwork


def condition_text(condition: Condition) -> str:
    parts = [str(p) for p in condition.positive]
    parts += ["-{" + " ".join(str(p) for p in conj) + "}" for conj in condition.negated]
    parts += [f"{a}!={b}" for a, b in condition.distinct]
    return " ".join(parts) or "(always)"


def action_text(rule: Rule) -> str:
    if rule.kind is RuleKind.GOAL_ELABORATION:
        return "goal " + " ".join(str(d) for d in rule.desired)
    if rule.kind is RuleKind.SELECT_NEXT_GOAL:
        return f"next goal {rule.next_goal}"
    if rule.kind is RuleKind.POLICY:
        return f"prefer {rule.op}"
    if rule.kind is RuleKind.ACTION_MODEL:
        effects = []
        for e in rule.effects:
            effects += [f"+{f}" for f in e.add] + [f"-{f}" for f in e.delete]
        return f"{rule.op} => " + " ".join(effects)
    if rule.kind is RuleKind.OPPORTUNISTIC:
        return f"interrupt with {rule.op}"
    return f"propose {rule.op}"


def rule_text(rule: Rule) -> list[str]:
    context = f"  [{rule.task or 'any task'}{' / ' + rule.goal if rule.goal else ''}]"
    return [f"{rule.kind.value} {rule.name}{context}",
            f"    if   {condition_text(rule.condition)}",
            f"    then {action_text(rule)}"]


def tcn_text(tcn: TaskConceptNetwork) -> list[str]:
    """A task as lines: the task, its slots, the goal graph (each node in the order of its
    number, then its ``next`` edges) and the subtasks; every line stands on its own."""
    lines = [f"task {tcn.handle} ({tcn.word}){' innate' if tcn.innate else ''}"]
    for slot in tcn.slots():
        kind = f"implicit, default {' '.join(slot.default) or '-'}" if slot.implicit \
            else f"{slot.role}"
        lines.append(f"  slot {slot.id}: {slot.slot_type.value} ({kind})")
    for node in goal_graph_nodes(tcn):
        lines.append(f"  {node_text(tcn, node)}")
        lines += [f"  {next_text(node, target, condition)}"
                  for target, condition in tcn.successors(node)]
    if not has_goals(tcn):
        lines.append(f"  {NO_GOALS}")
    lines += [f"  {subtask_text(tcn, node)}" for node, _ in tcn.subtasks()]
    return lines


# ---- the words of a goal graph (shared by :tcn, :graph and rosie diff) ----------------------
#: What an empty goal graph says (a task left before its first goal or step was taught).
NO_GOALS = "no goals yet"


@dataclass(frozen=True)
class Clause:
    """One part of what a goal node asks: ``achieve`` and its predicates joined by ``and``,
    ``avoid: no ?any with`` the pattern no believed thing may fit (its predicates over the
    quantified term joined by ``and``), ``all of, any order`` and its steps..."""

    head: str
    parts: tuple[str, ...]
    joiner: str = ", "

    def text(self) -> str:
        return f"{self.head}: {self.joiner.join(self.parts)}" if self.parts else self.head


def has_goals(tcn: TaskConceptNetwork) -> bool:
    return bool(tcn.successors(START)) or any(True for _ in tcn.nodes_of(NodeKind.GOAL))


def goal_graph_nodes(tcn: TaskConceptNetwork) -> list[str]:
    """start, the goals by number, terminal: a stable order for lines that diff well."""
    return [START, *tcn.nodes_of(NodeKind.GOAL), *tcn.nodes_of(NodeKind.TERMINAL)]


def fact_text(fact: Fact) -> str:
    """``in($1, $2)``; a term the face does not know (a quantifier...) is shown as it is."""
    return f"{fact.name}({', '.join(fact.args)})"


def goal_clauses(tcn: TaskConceptNetwork, node: str) -> list[Clause]:
    """What the goal ``node`` asks, in words (ch. 8.1-8.2): predicates to achieve, maintain
    or avoid; a subtask to execute, several in order, or a to-do list in any order."""
    loop = loop_clause(tcn, node)
    if loop is not None:
        return [loop]
    clauses = []
    predicates = tuple(fact_text(p) for p in tcn.predicates(node))
    if predicates:
        mode = tcn.mode(node)
        if mode is GoalMode.AVOID:  # no believed thing may fit the pattern
            predicates = (f"no {ANY} with {predicates[0]}", *predicates[1:])
        clauses.append(Clause(mode.value, predicates, " and "))
    steps = tcn.steps(node)
    ops = tuple(op_text(tcn.subtask(s)) for s in steps)
    if tcn.composite(node):
        clauses.append(Clause("all of, any order", ops or ("nothing yet",)))
    elif len(steps) == 1:
        clauses.append(Clause(f"execute {steps[0]}", ops))
    elif steps:
        clauses.append(Clause("execute in order", ops, ", then "))
    decision = decision_of(tcn, node)
    if not clauses and decision is not None:
        clauses.append(Clause("join", (f"where the branches from {decision} meet",)))
    where = tcn.where(node)
    if where:
        clauses.append(Clause("about things with", tuple(fact_text(f) for f in where), " and "))
    if not clauses:
        inner = ("its built-in procedure",) if tcn.innate else ("nothing yet",)
        clauses.append(Clause("execute", inner))
    return clauses


def op_text(op: Op) -> str:
    """A subtask as the dump shows it; a start clause or repetition with its role
    (``move1($1, on($2), at 08:15)``, ``times 3``, ``once over($4)``)."""
    parts = []
    for a in op.args:
        text = f"{a.relation}({a.value})" if a.relation else a.value
        parts.append(f"{a.role} {text}" if a.role in _SHOWN_ROLES else text)
    return f"{op.task}({', '.join(parts)})"


_SHOWN_ROLES = START_ROLES | {TIMES}


def loop_clause(tcn: TaskConceptNetwork, node: str) -> Clause | None:
    """``repeat, 4 times``, ``repeat, while``, ``repeat, for each plate on the table ($2)``,
    ``loop exit of goal1`` (ch. 9.5)."""
    role = loops.role(tcn, node)
    if role is None:
        return None
    if role is loops.LoopRole.EXIT:
        return Clause(f"loop exit of {tcn.graph.nodes[node]['repeat']}", ())
    data = tcn.graph.nodes[node]
    kind = loops.kind(tcn, node)
    how = f"{data.get('count', 0)} times" if kind is loops.LoopKind.COUNT else \
        f"for each {data.get('phrase') or 'thing'} ({data.get('thing', '')})" \
        if kind is loops.LoopKind.EACH else kind.value
    still = " (being taught)" if loops.is_open(tcn, node) else ""
    return Clause(f"repeat, {how}{still}", ())


def goal_words(tcn: TaskConceptNetwork, node: str) -> str:
    """``achieve: in($1, $2) and closed($2)``, ``maintain: closed($1)``, ``execute subtask2:
    pick-up1($1)``, ``all of, any order: open1($1), press1($2)``."""
    return "; ".join(c.text() for c in goal_clauses(tcn, node))


def node_text(tcn: TaskConceptNetwork, node: str) -> str:
    if tcn.kind(node) is NodeKind.GOAL:
        return f"{node}  {goal_words(tcn, node)}"
    return node


def condition_words(condition: Any) -> str:
    """`` if answered($3) and not imagined($2)`` (an edge's or a subtask's condition), or ''."""
    if not condition:
        return ""
    if isinstance(condition, list | tuple):
        parts = [fact_text(c) if isinstance(c, Fact) else _counter(str(c)) for c in condition]
        return " if " + " and ".join(parts)
    return f" if {condition}"


def _counter(text: str) -> str:
    """``^loop(goal1,4)`` in words: the loop counter of goal1 is 4; ``^loop-done(goal1)``:
    the for-each loop of goal1 has been through all its things."""
    if text.startswith(loops.FINISHED + "("):
        return f"loop {text[len(loops.FINISHED) + 1:-1]} went through all"
    if not text.startswith(loops.COUNTER + "("):
        return text
    repeat, _, count = text[len(loops.COUNTER) + 1:-1].partition(",")
    return f"loop counter of {repeat} = {count}"


def next_text(source: str, target: str, condition: Any) -> str:
    """``goal1 -> goal2 if answered($3)``."""
    return f"{source} -> {target}{condition_words(condition)}"


def subtask_owners(tcn: TaskConceptNetwork, node: str) -> list[str]:
    """The task and the goals a subtask is for: ``task`` first, then goal2 before goal10."""
    owners = [u for u, _, d in tcn.graph.in_edges(node, data=True) if d.get("kind") == "subtask"]
    return sorted(owners, key=lambda u: (u != "task", len(u), u))


def subtask_text(tcn: TaskConceptNetwork, node: str) -> str:
    """``subtask5: ask1($5, $1) if answer($4, no)  (of goal1)``."""
    owners = subtask_owners(tcn, node)
    of = f"  (of {', '.join(owners)})" if owners else ""
    return f"{node}: {tcn.subtask(node)}{condition_words(tcn.subtask_condition(node))}{of}"


def dump_text(knowledge: Knowledge) -> str:
    lines = [f"# rosie_cli knowledge ({knowledge.agent} agent)"]
    lines.append(f"# {len(knowledge.tasks)} tasks, {len(knowledge.rules)} rules")
    for handle in sorted(knowledge.tasks):
        lines += ["", *tcn_text(knowledge.tcn(handle))]
    by_kind: dict[RuleKind, list[Rule]] = {}
    for rule in knowledge.rules:
        by_kind.setdefault(rule.kind, []).append(rule)
    for kind in RuleKind:
        rules = sorted(by_kind.get(kind, []), key=lambda r: r.name)
        if rules:
            lines += ["", f"# {kind.value} rules ({len(rules)})"]
            for rule in rules:
                lines += rule_text(rule)
    if knowledge.edges:
        lines += ["", f"# semantic memory edges ({len(knowledge.edges)})"]
        lines += [edge_text(e) for e in sorted(knowledge.edges)]
    if knowledge.verbs:
        lines += ["", f"# verbs taught ({len(knowledge.verbs)})"]
        lines += [verb_text(w, t) for w, t in sorted(knowledge.verbs.items())]
    return "\n".join(lines) + "\n"


def verb_text(word: str, task: str) -> str:
    """``verb guide (task guide)``: a word taught as the verb of a new task."""
    return f"verb {word} (task {task})"


def edge_text(edge: Edge) -> str:
    """``mary --preferred drink--> soda``: the learned edge, long-term instances by name."""
    return f"edge {edge.head} --{edge.label}--> {edge.tail}"


def diff(a: Knowledge, b: Knowledge) -> list[str]:
    """What changed from ``a`` to ``b``, as knowledge changes (task added, goal changed...)."""
    out: list[str] = []
    for handle in sorted(set(a.tasks) | set(b.tasks)):
        if handle not in a.tasks:
            out.append(f"+ task {handle} added")
        elif handle not in b.tasks:
            out.append(f"- task {handle} removed")
        else:
            out += _task_changes(handle, a.tcn(handle), b.tcn(handle))
    rules_a = {r.name: r for r in a.rules}
    rules_b = {r.name: r for r in b.rules}
    for name in sorted(set(rules_a) | set(rules_b)):
        if name not in rules_a:
            out.append(f"+ {rules_b[name].kind.value} rule {name} added")
            out += ["    " + t for t in rule_text(rules_b[name])[1:]]
        elif name not in rules_b:
            out.append(f"- {rules_a[name].kind.value} rule {name} removed")
        elif rule_to_data(rules_a[name]) != rule_to_data(rules_b[name]):
            out.append(f"~ {rules_a[name].kind.value} rule {name} changed")
            out += ["    was " + t.strip() for t in rule_text(rules_a[name])[1:]]
            out += ["    now " + t.strip() for t in rule_text(rules_b[name])[1:]]
    edges_a, edges_b = set(a.edges), set(b.edges)
    out += [f"+ {edge_text(e)} added" for e in sorted(edges_b - edges_a)]
    out += [f"- {edge_text(e)} removed" for e in sorted(edges_a - edges_b)]
    verbs_a, verbs_b = set(a.verbs.items()), set(b.verbs.items())
    out += [f"+ {verb_text(*v)} added" for v in sorted(verbs_b - verbs_a)]
    out += [f"- {verb_text(*v)} removed" for v in sorted(verbs_a - verbs_b)]
    return out


def _task_changes(handle: str, a: TaskConceptNetwork, b: TaskConceptNetwork) -> list[str]:
    out: list[str] = []
    goals = sorted(set(a.nodes_of(NodeKind.GOAL)) | set(b.nodes_of(NodeKind.GOAL)))
    for goal in goals:
        was, now = _goal(a, goal), _goal(b, goal)
        if was is None:
            out.append(f"+ task {handle}: goal {goal} added: {now}")
        elif now is None:
            out.append(f"- task {handle}: goal {goal} removed")
        elif was != now:
            out.append(f"~ task {handle}: goal {goal} changed: {was} -> {now}")
    edges_a, edges_b = _edges(a), _edges(b)
    out += [f"+ task {handle}: next {e}" for e in sorted(edges_b - edges_a)]
    out += [f"- task {handle}: next {e}" for e in sorted(edges_a - edges_b)]
    subs_a = {_subtask(a, node) for node, _ in a.subtasks()}
    subs_b = {_subtask(b, node) for node, _ in b.subtasks()}
    out += [f"+ task {handle}: subtask {s}" for s in sorted(subs_b - subs_a)]
    out += [f"- task {handle}: subtask {s}" for s in sorted(subs_a - subs_b)]
    return out


def _goal(tcn: TaskConceptNetwork, goal: str) -> str | None:
    return goal_words(tcn, goal) if goal in tcn.graph else None


def _subtask(tcn: TaskConceptNetwork, node: str) -> str:
    return f"{tcn.subtask(node)}{condition_words(tcn.subtask_condition(node))}"


def _edges(tcn: TaskConceptNetwork) -> set[str]:
    return {next_text(node, target, condition) for node in tcn.graph.nodes
            for target, condition in tcn.successors(node)}
