"""A task's goal graph in English (explanation, the D7 the dissertation leaves out of scope):
what ``What is the goal of store?`` and ``How do you store a soda?`` answer.

The words come from the TCN alone: its slots (an argument is the thing named in the question,
or "the object"; an implicit one its default description), its goal nodes (predicates to
achieve, keep or avoid; steps to do), the conditions on its ``next`` edges (branches, which
meet again at their join node) and its loops (repeat and exit nodes). Nothing is canned: a
graph taught in another shape reads in that shape.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from rosie_cli.interaction.templates import next_goal_question as next_goal_question_text
from rosie_cli.interaction.templates import otherwise_question
from rosie_cli.interaction.trouble import Words
from rosie_cli.memory.facts import Fact, is_var, parse_fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.semantic import NAME_KEY
from rosie_cli.tasks import loops
from rosie_cli.tasks.branches import decision_of, join_at
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.tcn import (
    ANY,
    NEGATED,
    START,
    TERMINAL,
    GoalMode,
    NodeKind,
    SlotType,
    TaskConceptNetwork,
    is_slot,
)

#: How a relation reads before its target in a step ("put the soda into the fridge").
_INTO = {"on": "onto", "in": "into"}
#: Unary facts that read as something other than "X is NAME".
_UNARY = {"grabbed": "I am holding {0}", "current": "I am in {0}", "visible": "I can see {0}",
          "not-grabbed": "I am not holding {0}", "confirmed": "I have seen {0}"}
#: Binary facts that read as something other than "X is NAME Y".
_BINARY = {"holding": "{0} is holding {1}", "contains": "{0} contains {1}",
           "heard": "{0} has heard {1}", "next-to": "{0} is next to {1}"}
#: The word before a task's second argument when it has no relation ("remember the current
#: location as the starting location").
_SECOND = {"remember": "as", "recall": "as"}
#: the room the robot is in, as an edge's condition tests it (``current(?here)``)
_CURRENT = "current"
_HERE = "the room I am in"
#: Roles of a step that say when or how often, not what it is about.
_QUIET_ROLES = frozenset({"until", "when", "mode", "after", "at", "once", "times", "for"})

class GraphWords:
    """The goal graph of ``tcn`` in words; ``things`` names its slots ($1 -> "the soda"),
    ``verb`` says a task's word in English (``pick-up`` -> "pick up")."""

    def __init__(self, tcn: TaskConceptNetwork, things: Mapping[str, str],
                 verb: Callable[[str], str], kinds: frozenset[str] = frozenset()) -> None:
        self.tcn = tcn
        self.verb = verb
        #: the categories of things ("utensil"): ``utensil($1)`` reads "it is a utensil"
        self.kinds = kinds
        self.things = dict(things)
        for slot in tcn.slots():
            self.things.setdefault(slot.id, _slot_words(tcn, slot.id))

    # ---- the whole graph ----------------------------------------------------------------
    def clauses(self) -> list[str]:
        """What the task does, in order: ``I make sure that the soda is in the fridge and the
        fridge is closed``; branches with "if" and "otherwise", loops with how long."""
        return self._walk(START, TERMINAL, set())

    def _walk(self, node: str, stop: str, seen: set[str]) -> list[str]:
        """What is done after ``node`` until ``stop``, clause by clause."""
        out: list[str] = []
        while True:
            seen.add(node)
            successors = self.tcn.successors(node)
            if len(successors) > 1:  # a decision point (a loop's repeat is entered whole)
                join = _join(self.tcn, node) or stop
                out.append(self._branches(successors, join, seen))
                after = join
            elif successors:
                after = successors[0][0]
            else:
                break
            if after in (stop, TERMINAL) or after in seen:
                break
            node, said = self._enter(after, seen)
            if said:
                out.append(said)
        return out

    def _enter(self, node: str, seen: set[str]) -> tuple[str, str]:
        """Coming to ``node``: the node to go on from (a loop's exit) and what is done."""
        if loops.role(self.tcn, node) is loops.LoopRole.REPEAT:
            said = self._loop(node, seen)
            exit_node = loops.exit_of(self.tcn, node)
            seen.add(exit_node)
            return exit_node, said
        return node, self.goal(node)

    def _branches(self, successors: list[tuple[str, Any]], join: str, seen: set[str]) -> str:
        """``if the drawer is open, I close the drawer; otherwise I open the cupboard``."""
        said = []
        default = None
        for target, condition in successors:
            if not condition:
                default = target
                continue
            body = self._from(target, join, seen)
            said.append(f"if {self.condition(condition)}, {body or 'nothing more'}")
        if default is not None and default != join:
            said.append(f"otherwise {self._from(default, join, seen) or 'nothing more'}")
        return "; ".join(said)

    def _from(self, node: str, stop: str, seen: set[str]) -> str:
        """The clauses from ``node`` (itself included) until ``stop``."""
        if node == TERMINAL:
            return "I am done"
        if node == stop or node in seen:
            return ""
        node, first = self._enter(node, seen)
        rest = self._walk(node, stop, seen)
        return ", then ".join(p for p in [first, *rest] if p)

    def _loop(self, repeat: str, seen: set[str]) -> str:
        """``four times: I drive 1 meter, then I turn left``."""
        seen.add(repeat)
        kind = loops.kind(self.tcn, repeat)
        exit_node = loops.exit_of(self.tcn, repeat)
        data = self.tcn.graph.nodes[repeat]
        body = next((t for t, _ in self.tcn.successors(repeat) if t != exit_node), None)
        said = self._from(body, repeat, seen) if body is not None else ""
        if kind is loops.LoopKind.COUNT:
            how = f"{data.get('count', 0)} times"
        elif kind is loops.LoopKind.EACH:
            how = f"for each {data.get('phrase') or 'thing'}"
        else:
            edge = exit_node if kind is loops.LoopKind.UNTIL else body
            condition = next((c for t, c in self.tcn.successors(repeat) if t == edge), None)
            how = f"{kind.value} {self.condition(condition)}" if condition else kind.value
        return f"I do this {how}: {said or 'nothing yet'}"

    # ---- one goal node ------------------------------------------------------------------
    def goal(self, node: str) -> str:
        """What one goal node asks, as a clause (``I make sure that ...``, ``I open the
        fridge``); '' for a join or loop node."""
        tcn = self.tcn
        if tcn.kind(node) is not NodeKind.GOAL or decision_of(tcn, node) is not None or \
                loops.role(tcn, node) is not None:
            return ""
        clauses = []
        predicates = self.facts(list(tcn.predicates(node)))
        if predicates:
            mode = tcn.mode(node)
            if mode is GoalMode.AVOID:  # no believed thing may fit: the quantifier is "no"
                clauses.append("I make sure that " + _and(predicates).replace(" a ", " no ", 1)
                               .replace("a ", "no ", 1 if predicates[0].startswith("a ")
                                        else 0))
            elif mode is GoalMode.MAINTAIN:
                clauses.append(f"I keep it so that {_and(predicates)}")
            else:
                clauses.append(f"I make sure that {_and(predicates)}")
        steps = [self.step(tcn.subtask(s)) for s in tcn.steps(node)]
        if steps and tcn.composite(node):
            clauses.append(f"I do all of these, in any order: {_and(steps)}")
        elif steps:
            clauses.append(", then ".join(f"I {s}" for s in steps))
        return "; ".join(clauses)

    def step(self, op: Op) -> str:
        """A subtask template: ``put down the soda into the fridge``, ``drive 1 meter``."""
        parts = [self.verb(op.task)]
        for i, arg in enumerate(op.args):
            if arg.role in _QUIET_ROLES:
                continue
            if i == 1 and not arg.relation and _task(op.task) in _SECOND:
                parts.append(_SECOND[_task(op.task)])
            if arg.role == "arg1" and arg.relation and not is_slot(arg.relation):
                parts.append(f"{self.term(arg.value)} is {arg.relation}")  # "... is present"
                continue
            if arg.relation:
                relation = self.things.get(arg.relation, arg.relation) \
                    if is_slot(arg.relation) else arg.relation
                if relation:
                    parts.append(_INTO.get(relation, relation))
            parts.append(self.term(arg.value))
        return " ".join(parts)

    def fact(self, fact: Fact, also: Mapping[str, str] | None = None) -> str:
        """``in($1, $2)`` -> ``the soda is in the fridge``; ``also`` names more terms."""
        name = fact.name
        negated = name.startswith(NEGATED)
        if negated:
            name = name[len(NEGATED):]
        if is_slot(name):
            name = self.things.get(name, name)
        args = [(also or {}).get(a) or self.term(a) for a in fact.args]
        if len(args) == 1 and name in _UNARY:
            text = _UNARY[name].format(*args)
        elif len(args) == 1 and name in self.kinds:
            text = f"{args[0]} is {_a(name)}"
        elif len(args) == 1:
            text = f"{args[0]} is {name.replace('-', ' ')}"
        elif len(args) == 2:
            pattern = _BINARY.get(name, "{0} is " + name.replace("-", " ") + " {1}")
            text = pattern.format(*args)
        else:
            text = f"{name}({', '.join(args)})"
        return f"it is not so that {text}" if negated else text

    def condition(self, condition: Any) -> str:
        """An edge's condition: ``the drawer is open``, ``no person is in the room I am
        in``, ``it was done 4 times``."""
        if not isinstance(condition, list | tuple):
            return str(condition)
        facts = [c for c in condition if isinstance(c, Fact)]
        facts += [parse_fact(part) for c in condition if not isinstance(c, Fact)
                  for part in str(c).split(" and ") if "(" in part and not part.startswith("^")]
        said = [_counter(str(c)) for c in condition
                if not isinstance(c, Fact) and str(c).startswith("^")]
        return _and(said + self.facts([f for f in facts if not f.name.startswith("^")]))

    def facts(self, facts: list[Fact]) -> list[str]:
        """Facts as clauses; what a quantified term (``?any``) is comes first ("no person is
        in the room"), and the room the robot is in (``current(?here)``) is said so."""
        here = {f.args[0] for f in facts if f.name == _CURRENT and len(f.args) == 1
                and is_var(f.args[0])}
        kinds = [f.name for f in facts if f.args == (ANY,) and not f.name.startswith(NEGATED)]
        noun = " or ".join(kinds) or "thing"
        out = []
        for f in facts:
            if (f.name == _CURRENT and f.args[0] in here) or f.args == (ANY,):
                continue
            if ANY in f.args:
                negated = f.name.startswith(NEGATED)
                inner = Fact(f.name[len(NEGATED):] if negated else f.name, f.args)
                words = self.fact(inner, {ANY: "{}"} | {v: _HERE for v in here})
                out.append(words.replace("{}", f"{'no' if negated else 'a'} {noun}", 1))
                continue
            out.append(self.fact(f, {v: _HERE for v in here}))
        return out

    def term(self, term: str) -> str:
        if term == ANY:
            return "something"
        if term.startswith(NAME_KEY):
            return _name(term)
        return self.things.get(term, term) if is_slot(term) else term

    def opening(self) -> str:
        """``To store the object``: the task with its arguments."""
        slots = self.tcn.role_slots()
        args = [Arg(role, slots[(role, "value")], slots.get((role, "relation"), ""))
                for role in sorted({r for r, _ in slots}) if (role, "value") in slots]
        return "To " + self.step(Op(self.tcn.handle, tuple(args)))


def graph_words(tcn: TaskConceptNetwork, things: Mapping[str, str], words: Words
                ) -> GraphWords:
    """A task's graph in the agent's words: its verbs and the categories of its lexicon."""
    return GraphWords(tcn, things, words.verb, words.kinds)


def next_goal_question(tcn: TaskConceptNetwork | None, segment: TaskSegment, words: Words
                       ) -> str:
    """What the agent asks for next: at a decision point of a taught task where every branch
    has a condition and none holds (an if with no else; not inside a block being taught),
    what to do otherwise, naming what it was taught for; else the next goal or subtask."""
    if tcn is not None and not tcn.innate and not segment.blocks:
        things = {slot: words.the(h) for slot, h in tcn.bind(segment.op).items()
                  if h in words.describer.memory}
        taught = untaught_otherwise(graph_words(tcn, things, words), segment.goal)
        if taught:
            return otherwise_question(segment.task, taught)
    return next_goal_question_text(segment.task)


def untaught_otherwise(words: GraphWords, node: str) -> list[str]:
    """The conditions of the branches leaving ``node`` when every one has a condition (an
    if with no else): what the agent was taught for; [] when there is a way on anyway."""
    if node not in words.tcn.graph or loops.role(words.tcn, node) is not None:
        return []  # a loop's way out is taught with it
    successors = words.tcn.successors(node)
    if not successors or any(not condition for _, condition in successors):
        return []
    return [words.condition(condition) for _, condition in successors]


def _slot_words(tcn: TaskConceptNetwork, slot_id: str) -> str:
    """How a slot is said when the question names nothing for it: an implicit one by its
    default ("the fridge", a name, a quoted sentence), an argument by its role."""
    slot = tcn.slot(slot_id)
    if slot.role is None:
        quoted = next((w for w in slot.default if w.startswith('"')), None)
        if quoted is not None:
            return quoted
        if len(slot.default) == 1 and slot.default[0].startswith(NAME_KEY):
            return _name(slot.default[0])
        return "the " + " ".join(slot.default) if slot.default else "something"
    if slot.slot_type is SlotType.RELATION:  # a state ("Ensure a sentry is present.") or where
        return "" if slot.role == "arg1" else "on or in"
    return "the object" if slot.role == "arg1" else "the destination" \
        if any(s.role == slot.role and s.slot_type is SlotType.RELATION for s in tcn.slots()) \
        else "the other one"


def _counter(text: str) -> str:
    if text.startswith(loops.FINISHED + "("):
        return "every thing has had its turn"
    if text.startswith(loops.COUNTER + "("):
        return f"it was done {text[len(loops.COUNTER) + 1:-1].partition(',')[2]} times"
    return text


def _join(tcn: TaskConceptNetwork, decision: str) -> str | None:
    """Where the branches leaving ``decision`` meet (a join node; None: they do not)."""
    return join_at(tcn, decision) or next(
        (n for n in tcn.nodes_of(NodeKind.GOAL) if decision_of(tcn, n) == decision), None)


def _a(noun: str) -> str:
    """``a fork``, ``an apple``, ``a utensil`` (a "u" said "you")."""
    you = noun[:1] == "u" and len(noun) > 2 and noun[1] not in "aeiou" and noun[2] in "aeiou"
    return f"an {noun}" if noun[:1] in "aeiou" and not you else f"a {noun}"


def _name(term: str) -> str:
    """``name:eastern hallway`` -> Eastern Hallway."""
    return " ".join(w.capitalize() for w in term[len(NAME_KEY):].split())


def _task(handle: str) -> str:
    return handle.lstrip("!").rstrip("0123456789")


def _and(parts: list[str]) -> str:
    return " and ".join(parts)


def sentences(clauses: list[str], opening: str) -> str:
    """``To store the soda, I make sure that ... Then I close the fridge.``"""
    if not clauses:
        return ""
    first, *rest = clauses
    said = [f"{opening}, {first}.", *(f"Then {c}." for c in rest)]
    return " ".join(said)
