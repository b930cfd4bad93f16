"""Selecting the next goal in the goal graph and elaborating it onto the state (ch. 6.3.2, 6.4.1).

Rules first; when none exists for a goal node yet, the TCN is interpreted and the result is
compiled into rules (so the next time, the rule does it). Implicit arguments are anchored top
down: to an entity that has the slot's default description, or to a new one (ch. 5.3.3).
"""

from __future__ import annotations

import re
from itertools import islice

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match, match_all
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.rooms import CURRENT
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import NAME_KEY
from rosie_cli.memory.vocabulary import IMAGINED, MENTAL_MODIFIERS, OUTCOMES
from rosie_cli.memory.working import EntityKind, Origin
from rosie_cli.tasks import loops
from rosie_cli.tasks.conditions import HERE
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.innate.base import EXECUTED, executed_fact
from rosie_cli.tasks.innate.communication import description_fact, is_quoted
from rosie_cli.tasks.learning.compile import SlotVariables, goal_rule, next_goal_rules
from rosie_cli.tasks.tcn import ANY, START, GoalMode, NodeKind, Slot, TaskConceptNetwork

#: the bindings of a goal's rule compared when more than one fits (the first ones found)
MOST_BINDINGS = 64
#: the most things a for-each loop goes through (the ones found first)
MOST_THINGS = 1000


def _anchoring(bindings: dict[str, str], state: State
               ) -> tuple[int, int, list[tuple[str, int]]]:
    """Which entities a goal is about, when several fit its description (an implicit argument
    anchored in another room and the thing seen here): those in the room the robot is in
    first ("ensure a sentry is present": the sentry here, not the one in the motorpool), then
    those seen, then by handle, so that the choice does not depend on the order of a set."""
    values = [bindings[v] for v in sorted(bindings)]
    here = {f.args[0] for f in state.named(CURRENT)}
    elsewhere = sum(1 for v in values if not any(Fact(IN, (v, h)) in state for h in here))
    unseen = sum(1 for v in values if Fact("confirmed", (v,)) not in state)
    return elsewhere, unseen, [(v.rstrip("0123456789"), int(v[len(v.rstrip("0123456789")):]
                                                        or 0)) for v in values]


def _remembered(desired: Fact) -> bool:
    """A step that remembers a thing as what it is already (the eastern sentry-post as the
    starting location, when it is that): done, with nothing to do."""
    if desired.name != EXECUTED or desired.args[:1] != (REMEMBER,):
        return False
    values = {a for a in desired.args[1:] if a and not a.startswith("arg")}
    return len(values) == 1


def fresh(options: list[tuple[Fact, ...]], segment: TaskSegment, given: Op | None = None
          ) -> tuple[Fact, ...]:
    """The elaboration of a goal about the step just given, if one is; else the first whose
    steps this task instance has not done yet (another condiment the second time round a
    loop, ch. 9.5.1); else the first."""
    if given is not None:
        meant = executed_fact(given)
        return next((o for o in options if meant in o), options[0])
    done = {executed_fact(op) for op in segment.all_executed}
    return next((o for o in options if not done.issuperset(o)), options[0])


IN = "in"
#: the task that remembers a thing as another
REMEMBER = "remember1"
#: the category of people (an implicit argument of it is a person)
PERSON = "person"
#: the task that looks around the room the robot is in
LOOK_AROUND = "scan1"

_TERMS = re.compile(r"[$?][\w-]+")
_CURRENT = re.compile(rf"\b{CURRENT}\(([^)]*)\)")


def _finds(tcn: TaskConceptNetwork, node: str) -> bool:
    """Whether a branch's steps are about things found by their description: a branch for
    being in a room ("If you are in the motorpool, then complete the following tasks.":
    ensure a sentry, lock the vehicle) is about that room's things, which ones decided when
    the branch is taken, so after the look."""
    if node not in tcn.graph or tcn.kind(node) is not NodeKind.GOAL:
        return False
    slots = {s.id: s for s in tcn.slots()}
    return any(_described(slots.get(a.value)) for step in tcn.steps(node)
               for a in tcn.subtask(step).args)


def _described(slot: Slot | None) -> bool:
    return slot is not None and slot.implicit and bool(slot.default) and not any(
        w.startswith(NAME_KEY) or w in OUTCOMES or w in MENTAL_MODIFIERS or is_quoted(w)
        for w in slot.default)


def about_room(tcn: TaskConceptNetwork, condition: list[str] | None) -> bool:
    """Whether an edge's condition is about what is in the room: the room the robot is in
    (``?here``), anything (``?any``), or a thing the task finds by its description (an
    implicit argument), not only its arguments, where the robot is and what it knows."""
    slots = {s.id: s for s in tcn.slots()}
    text = _CURRENT.sub("", " ".join(condition or ()))  # where the robot is: it knows
    for term in _TERMS.findall(text):
        slot = slots.get(term)
        if term in (HERE, ANY) or (slot is not None and slot.implicit
                                   and not set(slot.default) & OUTCOMES):
            return True
    return False


class GoalGraph:
    def __init__(self, runtime: Runtime) -> None:
        self.rt = runtime

    def tcn(self, task: str) -> TaskConceptNetwork:
        return self.rt.tcns[task]

    def kept(self, segment: TaskSegment) -> bool:
        """Whether the task's current goal is one to keep (ch. 8.1.2) and was not let go:
        while it holds, the agent waits instead of going on to the next goal."""
        return segment.goal != START and not segment.released and \
            self.tcn(segment.task).mode(segment.goal) is GoalMode.MAINTAIN

    def next_goal(self, segment: TaskSegment) -> str | None:
        """The local id of the next goal node, or None when the graph does not say (or the
        task is interrupted, past its start: then the instructor gives the next one)."""
        tcn = self.tcn(segment.task)
        if segment.task in self.rt.interrupts and segment.goal != START:
            return None
        if loops.is_open(tcn, segment.goal):  # a loop being taught: its body comes next
            return None
        if not tcn.innate:
            for rule in next_goal_rules(tcn, segment.goal):
                self.rt.learn(rule)
        state = self.rt.state_with(segment.context())
        fitting = [rule for rule in self.rt.rules.get(RuleKind.SELECT_NEXT_GOAL, segment.task,
                                                      segment.goal_handle)
                   if rule.next_goal and next(rule.matches(state), None) is not None]
        if not fitting:
            return None
        # an edge with conditions is more specific than one without (ch. 9.4.3): preferred
        rule = next((r for r in fitting if tcn.conditioned(segment.goal, self._node(segment, r))),
                    fitting[0])
        self.rt.rules.note_fired(rule)
        return self._node(segment, rule)

    def loop_round(self, segment: TaskSegment, node: str) -> int:
        """The task goes from its current goal to ``node``: counts a loop's rounds (ch. 9.5);
        a for-each loop begun fixes the things it goes through."""
        if loops.starts(self.tcn(segment.task), segment.loops, node):
            segment.loop_items[node] = self.loop_things(segment, node)
        rounds = loops.entered(self.tcn(segment.task), segment.loops, segment.loop_items,
                               segment.goal, node)
        if rounds > 1:  # a new round may do again what an earlier one did from that state
            segment.done_from.clear()
        return rounds

    def loop_things(self, segment: TaskSegment, repeat: str) -> list[str]:
        """What a for-each loop's description fits now, in what the agent believes (more than
        a description: not imagined), by handle."""
        tcn = self.tcn(segment.task)
        thing, facts = loops.description(tcn, repeat)
        sv = SlotVariables(tcn)
        terms = {t for f in facts for t in f.args} - {thing}
        var = sv.term(thing)
        condition = Condition(sv.binding(terms) + tuple(sv.fact(f) for f in facts),
                              ((Fact(IMAGINED, (var,)),),))
        state = self.rt.state_with(segment.context_of_task())
        found = {b[var] for b in islice(match(condition, state), MOST_THINGS)}
        return sorted(found, key=lambda h: _anchoring({"?x": h}, state)[2])

    @staticmethod
    def _node(segment: TaskSegment, rule: Rule) -> str:
        assert rule.next_goal is not None
        return rule.next_goal[len(segment.task):]

    def look_first(self, segment: TaskSegment) -> Op | None:
        """Before a decision on what is in the room (an edge whose condition is about
        ``?here`` or about a thing the task finds by its description), the task looks around
        the room once: what is behind the robot is there too (ch. 10: "If a sentry is present,
        ...", "If a plate is on the table, ...")."""
        tcn = self.tcn(segment.task)
        if tcn.innate or segment.blocks or segment.goal not in tcn.graph or not any(
                about_room(tcn, c) or (self._here(tcn, c) and _finds(tcn, target))
                for target, c in tcn.successors(segment.goal)):
            return None
        return self.look_once(segment)

    def _here(self, tcn: TaskConceptNetwork, condition: list[str] | None) -> bool:
        """Whether a condition says the robot is in a room, and the room it is in fits."""
        rooms = _CURRENT.findall(" ".join(condition or ()))
        state = self.rt.memory.state()
        here = next((f.args[0] for f in state.named(CURRENT)), None)
        slots = {s.id: s for s in tcn.slots()}
        return bool(rooms) and here is not None and all(
            (slot := slots.get(term)) is None or not slot.implicit or all(
                description_fact(w, here) in state for w in slot.default)
            for term in rooms)

    def look_once(self, segment: TaskSegment) -> Op | None:
        """The look around the room the robot is in, unless this task has looked there since
        the robot came in."""
        if not self.unlooked(segment):
            return None
        segment.looked_in = self._visit()
        return Op(LOOK_AROUND, ())

    def unlooked(self, segment: TaskSegment) -> bool:
        """Whether the task has not looked around the room the robot is in since it came."""
        visit = self._visit()
        return visit is not None and segment.looked_in != visit

    def _visit(self) -> tuple[str, int] | None:
        here = next((f.args[0] for f in self.rt.memory.state().named(CURRENT)), None)
        return (here, self.rt.body.visit) if here is not None else None

    def _recollect(self, words: tuple[str, ...]) -> bool:
        """Bring back into mind a thing the description fits that was seen in another room
        (the CO, seen in the CO's office before the robot left it): an implicit argument is
        that thing, where it was seen, rather than a new one of unknown whereabouts."""
        mind = self.rt.mind
        if mind is None or any(is_quoted(w) for w in words):
            return False
        found = mind.rooms.recollect(frozenset(words), limit=1)
        for handle in found:
            mind.keep_for_task(handle)
        return bool(found)

    def mode(self, segment: TaskSegment, node: str) -> GoalMode:
        """How goal ``node`` is to hold (the start node: achieved)."""
        return GoalMode.ACHIEVE if node == START else self.tcn(segment.task).mode(node)

    def elaborate(self, segment: TaskSegment, node: str, given: Op | None = None
                  ) -> tuple[Fact, ...]:
        """The desired facts of goal ``node`` for this task instance (about ``given``, the
        step the instructor just gave, when it fits)."""
        if node == START:
            return ()
        handle = f"{segment.task}{node}"
        tcn = self.tcn(segment.task)
        if segment.listing == node:  # a to-do list still being taught: its rule comes once whole
            rule = goal_rule(tcn, node)
            state = self.rt.state_with(segment.op.context_facts())
            return next((tuple(d.substitute(b) for d in rule.desired)
                         for b in rule.matches(state)), ())
        if not self.rt.rules.get(RuleKind.GOAL_ELABORATION, segment.task, handle):
            self.rt.learn(goal_rule(tcn, node))
        if not tcn.innate:
            self.anchor_implicit(tcn)  # the task's implicit arguments, its subtasks' too
        return self._match(segment, handle, given) or ()

    def _match(self, segment: TaskSegment, handle: str, given: Op | None = None
               ) -> tuple[Fact, ...] | None:
        state = self.rt.state_with(segment.context_of_task())
        for rule in self.rt.rules.get(RuleKind.GOAL_ELABORATION, segment.task, handle):
            found = list(islice(rule.matches(state), MOST_BINDINGS))
            if found:
                self.rt.rules.note_fired(rule)
                found.sort(key=lambda b: _anchoring(b, state))
                return fresh([tuple(f for f in (d.substitute(b) for d in rule.desired)
                                    if not _remembered(f)) for b in found], segment, given)
        return None

    def anchor_implicit(self, tcn: TaskConceptNetwork) -> None:
        """Make sure each implicit argument's description matches some believed entity."""
        state = self.rt.memory.state()
        for slot in tcn.slots():
            if not slot.implicit or not slot.default or set(slot.default) & OUTCOMES \
                    or slot.id in loops.things(tcn):
                continue  # an answer, what was recalled: there when a subtask brings it;
                # what a for-each loop goes through: only what fits
            facts = [description_fact(w, "?x") for w in slot.default]
            if next(match_all(facts, state), None) is not None or self._recollect(slot.default):
                continue
            words = [w for w in slot.default if not is_quoted(w)]
            kinds = self.rt.memory.ontology.kinds(words)  # categories, affordances
            kind = EntityKind.MESSAGE if len(words) < len(slot.default) else \
                EntityKind.PERSON if PERSON in kinds else EntityKind.OBJECT
            entity = self.rt.memory.new_entity(kind, Origin.IMPLICIT, kinds)
            for f in facts:  # a message the task says: it says it again
                self.rt.memory.add_fact(f.substitute({"?x": entity.handle}))
            if kind is not EntityKind.MESSAGE:
                self.rt.memory.unseen_states(entity.handle)
                if set(words) & MENTAL_MODIFIERS:
                    self.rt.memory.add_fact(Fact(IMAGINED, (entity.handle,)))
            if self.rt.mind is not None:
                self.rt.mind.keep_for_task(entity.handle)
