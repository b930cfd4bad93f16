"""Correcting a learned goal graph (the recovery from instructional errors the dissertation
leaves out of scope, D8-D9): "The goal of store is not that the soda is in the fridge.",
"Replace the goal of store with the soda is on the shelf.", "Do not close the fridge."

The sentence's phrases are mapped onto the task's slots as teaching maps them: a phrase that
fits an implicit argument's description is that argument ("the fridge"); any other names an
argument of the task ("the soda": what is stored), or, in a new goal, a new implicit argument.
The goal graph is changed in place, and the rules compiled or learned from the old one go
(proposals of the steps that stay are kept); the agent compiles and learns them again the
next time it does the task. ``Undo.`` puts everything back.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.asking import DropStep, GoalCorrection
from rosie_cli.grammar.phrases import Determiner, GoalPredicate, NounPhrase
from rosie_cli.interaction import templates
from rosie_cli.interaction.goal_words import graph_words, sentences
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.tasks.tcn import NodeKind, SlotType, TaskConceptNetwork
from rosie_cli.tasks.untaught import rules_about

Commit = Callable[[], None]
EXAMPLES = ("The goal of store is not that the fridge is closed.",
            "Replace the goal of store with the soda is in the fridge.")


class GoalCorrections:
    def __init__(self, agent: Pupil) -> None:
        self.agent = agent

    def interpret(self, message: GoalCorrection | DropStep) -> Commit:
        if isinstance(message, DropStep):
            return self._drop_step(message)
        tcn = self._learned(message.verb, message.text)
        goals = [g for g in tcn.nodes_of(NodeKind.GOAL) if tcn.predicates(g)]
        if not goals:
            raise DialogueError(f"{tcn.word.capitalize()} has no goal to correct: it was "
                                "taught as steps.", text=message.text, examples=EXAMPLES)
        if message.replace:
            return self._replace(tcn, goals, message)
        return self._retract(tcn, goals, message)

    # ---- goals --------------------------------------------------------------------------
    def _retract(self, tcn: TaskConceptNetwork, goals: list[str],
                 message: GoalCorrection) -> Commit:
        wrong = [_Pattern(tcn, p) for p in message.predicates]
        found = [(g, [f for f in tcn.predicates(g) if any(w.fits(f) for w in wrong)])
                 for g in goals]
        found = [(g, facts) for g, facts in found if facts]
        if not found:
            raise DialogueError(f"That is not part of the goal of {tcn.word}. "
                                f"{self._goal_words(tcn, now=False)}", text=message.text,
                                examples=EXAMPLES)
        for goal, facts in found:
            if len(facts) == len(tcn.predicates(goal)):
                raise DialogueError(f"That is all of a goal of {tcn.word}: say what it is "
                                    "instead.", text=message.text, examples=EXAMPLES[1:])

        def retract() -> None:
            for goal, facts in found:
                kept = tuple(f for f in tcn.predicates(goal) if f not in facts)
                tcn.set_predicates(goal, kept, tcn.mode(goal))
            self._changed(tcn)
        return retract

    def _replace(self, tcn: TaskConceptNetwork, goals: list[str],
                 message: GoalCorrection) -> Commit:
        if len(goals) > 1:
            raise DialogueError(f"{tcn.word.capitalize()} has {len(goals)} goals, on "
                                "different branches: say which part is wrong.",
                                text=message.text, examples=EXAMPLES[:1])
        for p in message.predicates:
            if p.subject.determiner is Determiner.NO or p.negated or p.always:
                raise DialogueError("A corrected goal says what must hold: a negative or "
                                    "kept goal is taught as a new task.", text=message.text,
                                    examples=EXAMPLES[1:])

        def replace() -> None:
            facts = tuple(_Pattern(tcn, p).fact(new_slots=True) for p in message.predicates)
            tcn.set_predicates(goals[0], facts)
            self._changed(tcn)
        return replace

    # ---- steps --------------------------------------------------------------------------
    def _drop_step(self, message: DropStep) -> Commit:
        command = message.command
        found = [(tcn, goal, node) for tcn in self._taught()
                 for goal in tcn.nodes_of(NodeKind.GOAL) for node in tcn.steps(goal)
                 if tcn.subtask(node).task.rstrip("0123456789") == command.verb and
                 _step_fits(tcn, node, command.object)]
        if not found:
            raise DialogueError(f'I was not taught to {_words(message.text)} as a step of '
                                "any task.", text=message.text,
                                examples=("Do not close the fridge.",))
        tasks = sorted({tcn.word for tcn, _, _ in found})
        if len(tasks) > 1:
            raise DialogueError(f"That is a step of {' and of '.join(tasks)}: forget one of "
                                "them and teach it again.", text=message.text,
                                examples=tuple(f"Forget {t}." for t in tasks))
        busy = {s.task for s in self.agent.executor.stack}
        if any(tcn.handle in busy for tcn, _, _ in found):
            raise DialogueError(f'I am doing {tasks[0]} now; say "Stop." first.',
                                text=message.text, examples=("Stop.",))

        def drop() -> None:
            for tcn, goal, node in found:
                steps = tuple(s for s in tcn.steps(goal) if s != node)
                if steps or len(tcn.successors(goal)) != 1:
                    tcn.set_steps(goal, steps)
                else:
                    tcn.remove_goal(goal)
                self._changed(tcn)
        return drop

    # ---- helpers ------------------------------------------------------------------------
    def _learned(self, verb: str, text: str) -> TaskConceptNetwork:
        tcn = next((t for t in self._taught() if t.word == verb), None)
        if tcn is None:
            raise DialogueError(f"I was not taught {verb}: there is no goal of it to "
                                "correct.", text=text, examples=EXAMPLES)
        if any(s.task == tcn.handle for s in self.agent.executor.stack):
            raise DialogueError(f'I am doing {verb} now; say "Stop." first, then correct '
                                "it.", text=text, examples=("Stop.",))
        return tcn

    def _taught(self) -> list[TaskConceptNetwork]:
        return [t for _, t in sorted(self.agent.tcns.items()) if not t.innate]

    def _changed(self, tcn: TaskConceptNetwork) -> None:
        """Forget what was compiled or learned from the old graph, and say the new one."""
        gone = [r for r in rules_about(self.agent.rules, tcn.handle)
                if r.kind is not RuleKind.SUBTASK_PROPOSAL or not _still_a_step(tcn, r)]
        for rule in gone:
            self.agent.rules.remove(rule.name)
        said = f"{self._goal_words(tcn)} I forgot the {templates.rule_count(len(gone))} " \
               "I learned from what it was." if gone else self._goal_words(tcn)
        self.agent.events.emit(AgentSaid(said))

    def _goal_words(self, tcn: TaskConceptNetwork, now: bool = True) -> str:
        graph = graph_words(tcn, {}, self.agent.words)
        opening = graph.opening()
        if now:
            opening = f"Now, {opening[:1].lower()}{opening[1:]}"
        return sentences(graph.clauses(), opening) or f"{tcn.word.capitalize()} has no goal."


class _Pattern:
    """A clause of a correction over a task's slots: each phrase is the implicit argument it
    fits, or an argument of the task (any one)."""

    def __init__(self, tcn: TaskConceptNetwork, predicate: GoalPredicate) -> None:
        self.tcn = tcn
        self.name = predicate.name
        phrases = [predicate.subject] + ([predicate.object] if predicate.object else [])
        self.phrases = phrases
        self.slots = [_implicit(tcn, np) for np in phrases]

    def fits(self, fact: Fact) -> bool:
        if len(fact.args) != len(self.slots):
            return False
        if fact.name != self.name and not _is_relation_slot(self.tcn, fact.name):
            return False
        return all(arg == slot if slot is not None else _explicit(self.tcn, arg)
                   for arg, slot in zip(fact.args, self.slots, strict=True))

    def fact(self, new_slots: bool) -> Fact:
        """The clause as a goal fact: an argument phrase takes the task's arguments in
        order; a phrase for none of them a new implicit argument."""
        explicit = iter(s.id for s in self.tcn.slots()
                        if s.role is not None and s.slot_type is SlotType.OBJECT)
        args = []
        for np, slot in zip(self.phrases, self.slots, strict=True):
            if slot is None:
                slot = next(explicit, None)
            if slot is None and new_slots:
                slot = self.tcn.add_slot(SlotType.OBJECT, None, _np_words(np)).id
            args.append(slot or "?")
        return Fact(self.name, tuple(args))


def _still_a_step(tcn: TaskConceptNetwork, rule: Rule) -> bool:
    """Whether a subtask's proposal is of a step its goal still has."""
    goal = (rule.goal or "").removeprefix(tcn.handle)
    if goal not in tcn.graph or rule.op is None:
        return False
    return any(tcn.subtask(s).task == rule.op.task for s in tcn.steps(goal))


def _np_words(np: NounPhrase) -> tuple[str, ...]:
    if np.name is not None:
        return (f"name:{np.name}",)
    return (*np.adjectives, *((np.head,) if np.head else ()))


def _implicit(tcn: TaskConceptNetwork, np: NounPhrase) -> str | None:
    """The implicit argument a phrase fits: its description, or its noun alone."""
    words = _np_words(np)
    for slot in tcn.slots():
        if slot.implicit and slot.default and (slot.default == words or
                                               slot.default[-1:] == words[-1:]):
            return slot.id
    return None


def _explicit(tcn: TaskConceptNetwork, slot_id: str) -> bool:
    return any(s.id == slot_id and s.role is not None for s in tcn.slots())


def _is_relation_slot(tcn: TaskConceptNetwork, name: str) -> bool:
    return any(s.id == name and s.slot_type is SlotType.RELATION for s in tcn.slots())


def _step_fits(tcn: TaskConceptNetwork, node: str, np: NounPhrase | None) -> bool:
    """Whether a step's first thing is the one named: its implicit argument, or an
    argument of the task when the phrase fits no implicit one."""
    op = tcn.subtask(node)
    if np is None:
        return True
    first = next((a.value for a in op.args if a.role == "arg1"), None)
    if first is None:
        return False
    slot = _implicit(tcn, np)
    return first == slot if slot is not None else _explicit(tcn, first)


def _words(text: str) -> str:
    """"Do not close the fridge." -> close the fridge."""
    lowered = text.strip().rstrip(".!")
    for opening in ("do not ", "don't ", "never "):
        if lowered.lower().startswith(opening):
            return lowered[len(opening):]
    return lowered
