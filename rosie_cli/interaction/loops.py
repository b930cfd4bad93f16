"""Teaching loops (ch. 9.5.1-9.5.2, 9.7): "Repeat the following tasks three times." (``until
...``, ``while ...``) ... "Repeat.", and "For each plate on the table, move it into the sink.",
as answers to "What is the next goal or subtask of X?". What the loop is in the goal graph is
tasks/loops.py; here the sentence is checked (and refused with nothing changed) and then
committed: the repeat and exit nodes, the conditions on their edges over the task's slots.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import (
    Determiner,
    ForEach,
    GoalPredicate,
    RepeatEnd,
    RepeatKind,
    RepeatStart,
)
from rosie_cli.interaction.discourse import Satisfaction
from rosie_cli.interaction.each import Each
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.memory.facts import Fact
from rosie_cli.tasks import loops, teach
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.loops import LoopKind
from rosie_cli.tasks.tcn import ANY, NEGATED, TaskConceptNetwork

Commit = Callable[[], None]

EXAMPLES = ("Repeat the following tasks three times.",
            "Repeat the following task until the table is clear.",
            "Repeat the following tasks while a plate is on the table.",
            "Do the following tasks for each plate on the table.")
END_EXAMPLES = ("Repeat.", "End the loop.")


class Loops:
    def __init__(self, agent: Pupil, g: Grounder) -> None:
        self.agent = agent
        self.g = g
        self.each_ = Each(agent, g)

    def start(self, message: RepeatStart, segment: TaskSegment) -> Commit:
        """A repeat block begins after the current goal."""
        if message.kind is RepeatKind.EACH:
            return self.each_.block(message, segment)
        tcn = self.agent.tcns[segment.task]
        bound = Bound()
        conditions = [self._condition(p, bound, message.text) for p in message.conditions]

        def begin() -> None:
            terms = self._terms(tcn, segment, conditions, bound)
            repeat, _ = loops.add_loop(tcn, segment.goal, LoopKind(message.kind.value),
                                       message.count, terms)
            self.g.mention(bound)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            self.agent.executor.select_goal(segment, repeat)
        return begin

    def end(self, message: RepeatEnd, segment: TaskSegment) -> Commit:
        """"Repeat.": the innermost loop being taught goes back to its repeat node."""
        tcn = self.agent.tcns[segment.task]
        open_ = loops.open_loops(tcn)
        if not open_:
            raise DialogueError("There is no loop to repeat: begin one first.",
                                text=message.text, examples=EXAMPLES)
        repeat = open_[-1]
        if segment.goal == repeat:
            raise DialogueError("The loop has no steps yet: tell me what to repeat first.",
                                text=message.text, examples=("Drive forward 1 meter.",))

        def close() -> None:
            loops.close(tcn, segment.goal, repeat)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
        return close

    def each(self, message: ForEach, segment: TaskSegment) -> Commit:
        """"For each plate on the table, move it into the sink." (interaction/each.py)."""
        return self.each_.step_form(message, segment)

    def each_step(self, message: object, segment: TaskSegment) -> Commit | None:
        """A step of a for-each block being taught; None when none is open."""
        return self.each_.block_step(message, segment)

    def command(self, message: ForEach) -> Commit:
        """The for-each sentence as a command, when the agent is idle."""
        return self.each_.command(message)

    def _condition(self, p: GoalPredicate, bound: Bound, text: str) -> list[Fact]:
        """The facts of an until or while clause; a negative one ("the table is clear": no
        objects are on it) is a pattern that must match nothing."""
        if p.subject.determiner is Determiner.NO:
            target = self.g.resolve(p.object) if p.object is not None else None
            if target is not None and target.is_new and target.remembered is None:
                raise _unknown(p, text)
            held = [Fact(w, (ANY,)) for w in (p.subject.head or "object", *p.subject.adjectives)]
            index = bound.add(target) if target is not None else None
            return [Fact(p.name, (ANY, f"#{index}") if index is not None else (ANY,)), *held]
        start = len(bound.referents)
        facts = self.g.condition(p, bound)
        if any(r.is_new and r.remembered is None and not r.hypothetical
               for r in bound.referents[start:]):
            raise _unknown(p, text)
        return facts

    def _terms(self, tcn: TaskConceptNetwork, segment: TaskSegment,
               conditions: list[list[Fact]], bound: Bound) -> list[str]:
        """The conditions over the task's slots, as edge conditions are kept."""
        self.g.create(bound)
        mapper = teach.SlotMapper(tcn, segment.op, self.g.words(bound))
        out: list[str] = []
        for condition in conditions:
            facts = [mapper.fact(self.g.materialize_fact(f, bound), relation=False)
                     for f in condition]
            if ANY in {a for f in facts for a in f.args}:  # nothing may fit it
                out.append(NEGATED + " and ".join(str(f) for f in facts))
            else:
                out += [str(f) for f in facts]
        return out


def _unknown(p: GoalPredicate, text: str) -> DialogueError:
    what = p.object.text if p.subject.determiner is Determiner.NO and p.object else \
        p.subject.text
    return DialogueError(f'I don\'t know of {what}: a loop\'s condition must be about '
                         'things I know of.', text=text, examples=EXAMPLES)
