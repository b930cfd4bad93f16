"""For-each loops (ch. 9.5.3, 9.7: "beyond the scope of this work"; built here): "For each
plate on the table, move it into the sink." as a step of a task being taught, its block form
("Do the following tasks for each plate on the table." ... "Repeat."), and the same sentence
as a command. "For each plate on the table" is a description of things in mind, no one
referent: nothing is created for it. In the step, "it" (or "the plate") is the loop's current
thing: a placeholder the task's slot for it stands for, bound when the loop runs by
``^each(R,$n)`` (tasks/loops.py). Checked first (refused with nothing changed), then
committed."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import Command, Determiner, ForEach, NounPhrase, RepeatStart
from rosie_cli.interaction.discourse import Purpose, Satisfaction, Segment
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.interaction.reference import Referent
from rosie_cli.interaction.starts import with_start
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import IMAGINED
from rosie_cli.tasks import loops, teach
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.loops import LoopKind
from rosie_cli.tasks.tcn import SlotType, TaskConceptNetwork

Commit = Callable[[], None]

#: What "it" stands for in a for-each step until the loop binds it (never an entity).
PLACEHOLDER = "each?"
EXAMPLES = ("For each plate on the table, move it into the sink.",
            "Do the following tasks for each plate on the table.")


@dataclass(frozen=True)
class Description:
    """The things a for-each loop goes through: its thing (a hypothetical referent) and the
    facts it must fit, over the message's referents (``plate(#0)``, ``on(#0,#1)``)."""

    thing: Referent
    facts: tuple[Fact, ...]
    phrase: str


class _About(Grounder):
    """Grounds a step of a for-each loop: "it", or "the plate", is the loop's current thing."""

    def __init__(self, agent: Pupil, thing: Referent) -> None:
        super().__init__(agent)
        self.thing = thing
        self.used = False

    def resolve(self, np: NounPhrase) -> Referent:
        if _means(np, self.thing.words):
            self.used = True
            return self.thing
        return super().resolve(np)


def _means(np: NounPhrase, words: tuple[str, ...]) -> bool:
    if np.determiner is Determiner.IT:
        return True
    return np.determiner is Determiner.THE and np.head is not None and np.head in words \
        and set(np.adjectives) <= set(words) and np.restriction is None and np.of is None


class Each:
    def __init__(self, agent: Pupil, g: Grounder) -> None:
        self.agent = agent
        self.g = g

    # ---- the messages -------------------------------------------------------------------
    def step_form(self, message: ForEach, segment: TaskSegment) -> Commit:
        """"For each plate on the table, move it into the sink.": a loop of one step."""
        bound = Bound()
        d, op = self._about_each(message, bound)

        def learn() -> None:
            tcn = self.agent.tcns[segment.task]
            mapper, slot = self._mapper(tcn, segment, bound, d.thing)
            repeat = self._loop(tcn, segment, bound, d, mapper, slot)
            node, step, ground = self._body(tcn, repeat, repeat, op, bound, mapper,
                                            message.command.verb)
            loops.close(tcn, node, repeat)
            self._learned(bound)
            self.agent.executor.select_goal(segment, repeat)
            self._compile(tcn, step, ground, segment, repeat)
        return learn

    def block(self, message: RepeatStart, segment: TaskSegment) -> Commit:
        """"Do the following tasks for each plate on the table.": its steps come next."""
        assert message.each is not None
        bound = Bound()
        d = self._describe(message.each, bound, message.text)

        def begin() -> None:
            tcn = self.agent.tcns[segment.task]
            mapper, slot = self._mapper(tcn, segment, bound, d.thing)
            repeat = self._loop(tcn, segment, bound, d, mapper, slot)
            self._learned(bound)
            self.agent.executor.select_goal(segment, repeat)
        return begin

    def block_step(self, message: object, segment: TaskSegment) -> Commit | None:
        """A step of a for-each block being taught (None when no such block is open): "it"
        and "the plate" are the current thing."""
        tcn = self.agent.tcns[segment.task]
        repeat = loops.innermost_each(tcn)
        if repeat is None or not isinstance(message, Command):
            return None
        slot, _ = loops.description(tcn, repeat)
        thing = Referent(None, tcn.slot(slot).default, hypothetical=True)
        bound = Bound()
        op, used = self._step(message, bound, thing)

        def learn() -> None:
            mapper, _ = self._mapper(tcn, segment, bound, thing, slot)
            node, step, ground = self._body(tcn, segment.goal, repeat if used else None, op,
                                            bound, mapper, message.verb)
            self._learned(bound)
            if used:
                self.agent.executor.select_goal(segment, node)
                self._compile(tcn, step, ground, segment, repeat)
                return
            self.agent.compile_subtask(tcn, step, ground)
            self.agent.executor.select_goal(segment, node, ground)
            self.agent.executor.instructed_subtask(segment, ground)
        return learn

    def command(self, message: ForEach) -> Commit:
        """The sentence as a command: the command once for each thing that fits now, in the
        order of their handles (no task is learned for it)."""
        bound = Bound()
        d, op = self._about_each(message, bound)

        def run() -> None:
            self._place(bound, d.thing)
            ground = self.g.materialize(op, bound)
            items = self._fitting(d, bound)
            ops = [ground.renamed({PLACEHOLDER: item}) for item in items]
            if not ops:  # nothing fits: done at once
                self.agent.events.emit(AgentSaid(f"I know of no {d.phrase}: there is nothing "
                                                 "to do."))
                return
            self.g.ensure_tcn(message.command.verb, ops[0])
            self.agent.dialogue.clear()
            self.g.mention(bound)
            self.agent.discourse.push(Segment(Purpose.EXECUTE_TASK, Satisfaction.ACTION_EVENT,
                                              ops[0]))
            self.agent.executor.start(ops[0]).then = tuple(ops[1:])
        return run

    # ---- checking -----------------------------------------------------------------------
    def _about_each(self, message: ForEach, bound: Bound) -> tuple[Description, Op]:
        """The things the sentence goes through and its command about the current one ("it",
        "the plate"); a command not about them is refused."""
        d = self._describe(message.each, bound, message.text)
        op, used = self._step(message.command, bound, d.thing)
        if not used:
            raise _not_about(d, message.text)
        return d, op

    def _describe(self, np: NounPhrase, bound: Bound, text: str) -> Description:
        words = tuple(dict.fromkeys((*np.adjectives, *([np.head] if np.head else []))))
        thing = Referent(None, words, phrase=np.text, hypothetical=True)
        index = bound.add(thing)
        facts = [Fact(w, (f"#{index}",)) for w in words]
        if np.restriction is not None:
            target = self.g.resolve(np.restriction.target)
            if target.is_new and target.remembered is None:
                raise DialogueError(f"I don't know of {np.restriction.target.text}: a for-each "
                                    "loop goes through things I know of.", text=text,
                                    examples=EXAMPLES)
            facts.append(Fact(np.restriction.relation, (f"#{index}", f"#{bound.add(target)}")))
        return Description(thing, tuple(facts), np.text)

    def _step(self, command: Command, bound: Bound, thing: Referent) -> tuple[Op, bool]:
        about = _About(self.agent, thing)
        op = with_start(about, command, about.task_op(command, bound), bound)
        if op.task in {s.task for s in self.agent.executor.stack}:
            raise DialogueError(f"I'm already doing {command.verb}; tell me a step of the "
                                "current task.", text=command.text)
        return op, about.used

    # ---- committing ---------------------------------------------------------------------
    def _place(self, bound: Bound, thing: Referent) -> None:
        """Every mention of the loop's thing stands for the placeholder."""
        for index, referent in enumerate(bound.referents):
            if referent is thing:
                bound.handles[index] = PLACEHOLDER
        self.g.create(bound)

    def _mapper(self, tcn: TaskConceptNetwork, segment: TaskSegment, bound: Bound,
                thing: Referent, slot: str | None = None) -> tuple[teach.SlotMapper, str]:
        """The slots of the message's entities; the loop's thing is a new implicit slot (or
        ``slot``, the open block's)."""
        self._place(bound, thing)
        mapper = teach.SlotMapper(tcn, segment.op, self.g.words(bound))
        if slot is None:
            slot = tcn.add_slot(SlotType.OBJECT, None, thing.words).id
        mapper.slot_of[PLACEHOLDER] = slot
        return mapper, slot

    def _loop(self, tcn: TaskConceptNetwork, segment: TaskSegment, bound: Bound,
              d: Description, mapper: teach.SlotMapper, slot: str) -> str:
        terms = [str(mapper.fact(self.g.materialize_fact(f, bound), relation=False))
                 for f in d.facts]
        repeat, _ = loops.add_loop(tcn, segment.goal, LoopKind.EACH, conditions=terms,
                                   thing=slot, phrase=d.phrase)
        return repeat

    def _body(self, tcn: TaskConceptNetwork, after: str, repeat: str | None, op: Op,
              bound: Bound, mapper: teach.SlotMapper, verb: str) -> tuple[str, str, Op]:
        """A step of the loop after ``after``; about the current thing of ``repeat``."""
        ground = self.g.materialize(op, bound)
        self.g.ensure_tcn(verb, ground)
        slot = mapper.slot_of[PLACEHOLDER]
        where = [loops.current(repeat, slot)] if repeat is not None else []
        node, step = loops.add_step(tcn, after, mapper.op(ground), where)
        return node, step, ground

    def _learned(self, bound: Bound) -> None:
        self.g.mention(bound)
        self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)

    def _compile(self, tcn: TaskConceptNetwork, step: str, ground: Op,
                 segment: TaskSegment, repeat: str) -> None:
        """The step's proposal rule, from what it is about now (the first thing, if any)."""
        items = segment.loop_items.get(repeat, [])
        n = segment.loops.get(repeat, 0)
        now = items[n - 1] if 0 < n <= len(items) else items[0] if items else None
        self.agent.compile_subtask(tcn, step, ground.renamed({PLACEHOLDER: now})
                                   if now is not None else ground)

    def _fitting(self, d: Description, bound: Bound) -> list[str]:
        """What the description fits now (more than a description), by handle."""
        state = self.agent.memory.state()
        facts = [self.g.materialize_fact(f, bound) for f in d.facts]
        pools = [{f.args[0] for f in state.named(p.name) if f.args[1:] == p.args[1:]}
                 for p in facts]
        found = set.intersection(*pools) if pools else set()
        found = {h for h in found if Fact(IMAGINED, (h,)) not in state}
        return sorted(found, key=_order)


def _order(handle: str) -> tuple[str, int]:
    stem = handle.rstrip("0123456789")
    return (stem, int(handle[len(stem):] or 0))


def _not_about(d: Description, text: str) -> DialogueError:
    head = d.thing.words[-1] if d.thing.words else "thing"
    return DialogueError(f'The step must be about each {head}: say "it" or "the {head}" '
                         'in it.', text=text, examples=EXAMPLES)
