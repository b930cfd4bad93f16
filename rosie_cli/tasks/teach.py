"""Extending a Task Concept Network from instruction (ch. 6.3.1-6.3.3).

A new task's structure comes from its first command: each argument becomes a slot. A goal or a
subtask given later is mapped onto those slots: an entity (or relation) that is also an argument
of the command shares its slot (an explicit argument); any other entity becomes an implicit slot
keeping the description the instructor used ("the garbage"), which is never generalized.
"""

from __future__ import annotations

from collections.abc import Mapping

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks import conditions
from rosie_cli.tasks.tcn import TERMINAL, GoalMode, SlotType, TaskConceptNetwork


def new_tcn(word: str, op: Op) -> TaskConceptNetwork:
    """The TCN of a task first commanded as ``op``: one slot per argument (and relation)."""
    tcn = TaskConceptNetwork(op.task, word)
    for arg in op.args:
        if arg.relation:
            tcn.add_slot(SlotType.RELATION, arg.role)
        tcn.add_slot(SlotType.OBJECT, arg.role)
    return tcn


class SlotMapper:
    """Maps the values of one task instance onto a TCN's slots, adding implicit slots."""

    def __init__(self, tcn: TaskConceptNetwork, op: Op, words: Mapping[str, tuple[str, ...]]):
        self.tcn = tcn
        self.words = words
        self.slot_of: dict[str, str] = {}
        self.relation_slot: dict[str, str] = {}
        for slot, value in tcn.bind(op).items():
            if tcn.slot(slot).slot_type is SlotType.RELATION:
                self.relation_slot[value] = slot
            else:
                self.slot_of[value] = slot

    def entity(self, handle: str) -> str:
        """The slot of an entity; a new implicit slot for one described anew, unless the task
        has one with the very same description ("the storage location" again)."""
        if handle not in self.slot_of and handle not in self.words:
            return handle  # a constant ("2 meters", "permanently"), not an entity
        if handle not in self.slot_of:
            default = self.words.get(handle, ())
            same = next((s.id for s in self.tcn.slots()
                         if s.implicit and default and s.default == default
                         and s.id not in self.slot_of.values()), None)
            self.slot_of[handle] = same or self.tcn.add_slot(SlotType.OBJECT, None, default).id
        return self.slot_of[handle]

    def relation(self, name: str) -> str:
        return self.relation_slot.get(name, name)

    def is_relation(self, name: str) -> bool:
        """A state the command named ("Keep the door closed."): the task's argument."""
        return name in self.relation_slot

    def fact(self, f: Fact, relation: bool) -> Fact:
        name = self.relation(f.name) if relation else f.name
        return Fact(name, tuple(self.entity(a) for a in f.args))

    def op(self, sub: Op) -> Op:
        return Op(sub.task, tuple(Arg(a.role, self.entity(a.value),
                                      self.relation(a.relation) if a.relation else "")
                                  for a in sub.args))


def learn_goal(tcn: TaskConceptNetwork, after: str, op: Op, predicates: list[Fact],
               words: Mapping[str, tuple[str, ...]], only: bool,
               condition: tuple[Fact, ...] = (), mode: GoalMode = GoalMode.ACHIEVE) -> str:
    """Add a goal node after ``after``; with ``only`` it leads to the terminal node.
    ``condition``: when this goal is the one to choose (deliver to a person, or to a place);
    ``mode``: achieved, kept (a maintenance goal, ch. 8.1.2), or none of its predicates to
    hold (AVOID, 8.1.3: over the quantified term ``ANY``)."""
    mapper = SlotMapper(tcn, op, words)
    templates = tuple(mapper.fact(p, relation=len(p.args) == 2 or mapper.is_relation(p.name))
                      for p in predicates)
    node = tcn.add_goal(after, templates, condition=_edge_condition(mapper, condition),
                        mode=mode)
    if only:
        tcn.add_next(node, TERMINAL)
    return node


def learn_procedural_goal(tcn: TaskConceptNetwork, after: str, op: Op, sub: Op,
                          words: Mapping[str, tuple[str, ...]],
                          condition: tuple[Fact, ...] = (),
                          where: tuple[Fact, ...] = ()) -> tuple[str, str]:
    """Add a goal node whose goal is to execute ``sub`` (ch. 8.2), chosen after ``after``
    when ``condition`` holds (a branch, ch. 9.4.3); returns (goal, subtask). ``where``: what
    its things must be when it is chosen ("a plate from the table")."""
    mapper = SlotMapper(tcn, op, words)
    node = tcn.add_goal(after, condition=_edge_condition(mapper, condition))
    if where:
        tcn.set_where(node, tuple(str(mapper.fact(f, relation=False)) for f in where))
    subtask = tcn.add_subtask(node, mapper.op(sub))
    tcn.add_steps(node, (subtask,))
    return node, subtask


def learn_subtask(tcn: TaskConceptNetwork, owner: str, op: Op, sub: Op,
                  words: Mapping[str, tuple[str, ...]], condition: tuple[Fact, ...] = ()) -> str:
    """Add ``sub`` as a subtask of the task (for the goal ``owner``), to be done when
    ``condition`` holds."""
    mapper = SlotMapper(tcn, op, words)
    template = mapper.op(sub)
    return tcn.add_subtask(owner, template, tuple(mapper.fact(c, relation=False)
                                                  for c in condition))


def learn_terminal(tcn: TaskConceptNetwork, after: str) -> None:
    tcn.add_next(after, TERMINAL)


def learn_conditional_end(tcn: TaskConceptNetwork, after: str, op: Op,
                          condition: tuple[Fact, ...],
                          words: Mapping[str, tuple[str, ...]]) -> None:
    """"If a sentry is present, then finish the task.": the task ends after ``after`` when
    ``condition`` holds."""
    tcn.add_next(after, TERMINAL, _edge_condition(SlotMapper(tcn, op, words), condition))


def _edge_condition(mapper: SlotMapper, condition: tuple[Fact, ...]) -> list[str] | None:
    """A ``next`` edge's condition over the task's slots (``not ...``: must not hold)."""
    return conditions.strings(mapper.fact(c, relation=False) for c in condition) or None


def learn_list(tcn: TaskConceptNetwork, after: str, op: Op | None = None,
               condition: tuple[Fact, ...] = (), words: Mapping[str, tuple[str, ...]] | None = None,
               places: frozenset[str] = frozenset()) -> str:
    """A to-do list after ``after`` ("Complete the following tasks.", ch. 8.2.1): a goal node
    done when all its steps are, in any order; its steps come with :func:`learn_list_item`.
    ``condition``: on a branch, when the list is the one to do (ch. 10.2.5, "If you are in the
    motorpool, then complete the following tasks."); ``places``: the places it says the robot
    is in, which stay those places (not the task's argument)."""
    when = None
    if condition and op is not None:
        mapper = SlotMapper(tcn, op, words or {})
        for place in places:
            mapper.slot_of.pop(place, None)
        when = _edge_condition(mapper, condition)
    return tcn.add_goal(after, composite=True, condition=when)


def learn_list_item(tcn: TaskConceptNetwork, goal: str, op: Op, sub: Op,
                    words: Mapping[str, tuple[str, ...]]) -> str:
    """Add ``sub`` to the to-do list ``goal``; returns its subtask node."""
    subtask = tcn.add_subtask(goal, SlotMapper(tcn, op, words).op(sub))
    tcn.add_steps(goal, (subtask,))
    return subtask
