"""Dumping learned knowledge as text, and diffing two knowledge files as knowledge changes."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.persistence import Knowledge, rule_to_data
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.semantic import Edge
from rosie_cli.tasks.tcn import GoalMode, NodeKind, TaskConceptNetwork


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
    return f"propose {rule.op}"


def rule_text(rule: Rule) -> list[str]:
    context = f"  [{rule.task or 'any task'}{' / ' + rule.goal if rule.goal else ''}]"
    return [f"{rule.kind.value} {rule.name}{context}",
            f"    if   {condition_text(rule.condition)}",
            f"    then {action_text(rule)}"]


def tcn_text(tcn: TaskConceptNetwork) -> list[str]:
    lines = [f"task {tcn.handle} ({tcn.word}){' innate' if tcn.innate else ''}"]
    for slot in tcn.slots():
        kind = f"implicit, default {' '.join(slot.default) or '-'}" if slot.implicit \
            else f"{slot.role}"
        lines.append(f"  slot {slot.id}: {slot.slot_type.value} ({kind})")
    for node in ["start", *tcn.nodes_of(NodeKind.GOAL)]:
        for target, condition in tcn.successors(node):
            when = f" if {' and '.join(condition)}" if condition else ""
            lines.append(f"  next {node} -> {target}{when}")
    for node in tcn.nodes_of(NodeKind.GOAL):
        preds = " ".join(str(p) for p in tcn.predicates(node))
        steps = " ".join(str(tcn.subtask(s)) for s in tcn.steps(node))
        lines.append(f"  {node}: " + ("no " if tcn.mode(node) is GoalMode.AVOID else "")
                     + (preds or f"execute {steps}"))
    for node, op in tcn.subtasks():
        lines.append(f"  {node}: {op}")
    return lines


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
    subs_a = {str(op) for _, op in a.subtasks()}
    subs_b = {str(op) for _, op in b.subtasks()}
    out += [f"+ task {handle}: subtask {s}" for s in sorted(subs_b - subs_a)]
    out += [f"- task {handle}: subtask {s}" for s in sorted(subs_a - subs_b)]
    return out


def _goal(tcn: TaskConceptNetwork, goal: str) -> str | None:
    if goal not in tcn.graph:
        return None
    preds: tuple[Fact, ...] = tcn.predicates(goal)
    steps = [str(tcn.subtask(s)) for s in tcn.steps(goal)]
    return " ".join(str(p) for p in preds) or "execute " + " ".join(steps)


def _edges(tcn: TaskConceptNetwork) -> set[str]:
    out = set()
    for node in tcn.graph.nodes:
        for target, _ in tcn.successors(node):
            out.add(f"{node} -> {target}")
    return out
