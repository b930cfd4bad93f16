"""Interpreting a message in the context of the discourse (ch. 4.2.2).

Interpretation happens in two phases: first every referring expression is resolved and the
message is checked against what the agent is doing and what the task looks like (this may
raise an :class:`InputError`, and then nothing has changed); then the accepted message is
committed: new entities are created, the TCN is extended, the task stack is changed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from rosie_cli.errors import DialogueError, InputError
from rosie_cli.events import AgentSaid, Note
from rosie_cli.grammar.messages import (
    Command,
    Done,
    GoalDescription,
    GoalPredicate,
    Message,
    NounPhrase,
    Statement,
    Unknown,
    YesNo,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.discourse import Purpose, Satisfaction, Segment
from rosie_cli.interaction.reference import Referent
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import COMPLEMENT
from rosie_cli.memory.working import EntityKind, Origin
from rosie_cli.tasks import teach
from rosie_cli.tasks.innate import BY_WORD

if TYPE_CHECKING:
    from rosie_cli.agent import Agent

Commit = Callable[[], None]

_NOT_TASKS = {"pick": "pick up", "switch": "switch on", "set": "set down"}


@dataclass
class Bound:
    """Referents of one message, materialized into entity handles on commit."""

    referents: list[Referent] = field(default_factory=list)
    handles: dict[int, str] = field(default_factory=dict)

    def add(self, referent: Referent) -> int:
        self.referents.append(referent)
        return len(self.referents) - 1


class Interpreter:
    def __init__(self, agent: Agent) -> None:
        self.agent = agent

    # ---- entry --------------------------------------------------------------------------
    def interpret(self, readings: list[Message]) -> Commit:
        waiting = self.agent.discourse.waiting
        errors: list[InputError] = []
        for message in readings:
            try:
                return self._interpret(message, waiting)
            except InputError as error:
                errors.append(error)
        raise errors[0]

    def _interpret(self, message: Message, waiting: Segment | None) -> Commit:
        if waiting is not None and isinstance(message, Command) and message.verb == "stop" \
                and message.object is None:
            return self.agent.stop
        if waiting is None:
            if isinstance(message, Command):
                return self._new_task(message)
            if isinstance(message, Statement):
                return self._statement(message, acknowledge=True)
            raise DialogueError(_idle_complaint(message), text=message.text,
                                examples=("Move the fork onto the table.",))
        if waiting.purpose is Purpose.LEARN_NEXT_GOAL:
            return self._next_goal(message)
        if waiting.purpose is Purpose.GET_FIND_HELP:
            return self._find_help(message)
        return self._next_subtask(message)

    # ---- telling the agent where things are ---------------------------------------------
    def _statement(self, message: Statement, acknowledge: bool = False) -> Commit:
        p = message.predicate
        if p.object is None or p.name not in ("in", "on") or p.negated:
            raise DialogueError("I can only be told where something is, e.g. \"The stapler "
                                "is in the copy room.\"", text=message.text)
        bound = Bound()
        for np in (p.subject, p.object):
            referent = self._resolve(np)
            if referent.is_new and referent.remembered is None:
                raise DialogueError(f'I don\'t know "{np.text}".', text=message.text)
            bound.add(referent)

        def tell() -> None:
            told = self._materialize_fact(Fact(p.name, ("#0", "#1")), bound)
            handle, target = told.args
            room = self.agent.rooms.waypoint_of(target)
            if room is None and target in self.agent.memory:
                room = self.agent.memory.entity(target).room
            self.agent.memory.tell(handle, Fact(p.name, (handle, target)), room)
            self.agent.body.anchoring.recompute_spatial()
            self.agent.dialogue.mention(handle)
            if acknowledge:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return tell

    def _find_help(self, message: Message) -> Commit:
        segment = self.agent.executor.stack.top
        assert segment is not None
        if isinstance(message, Statement):
            tell = self._statement(message)

            def told() -> None:
                tell()
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            return told
        if isinstance(message, Unknown):
            return lambda: self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
        if isinstance(message, Command):
            bound = Bound()
            sub = self._subtask_op(message, bound)

            def go() -> None:
                ground = self._materialize(sub, bound)
                self._mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.instructed_subtask(segment, ground)
            return go
        raise DialogueError("I asked for help finding something.", text=_text(message),
                            examples=("The stapler is in the copy room.",
                                      "Go to the kitchen.", "Unknown."))

    # ---- commands -----------------------------------------------------------------------
    def _new_task(self, command: Command) -> Commit:
        bound = Bound()
        op = self._task_op(command, bound)

        def commit() -> None:
            ground = self._materialize(op, bound)
            if ground.task not in self.agent.tcns:
                self.agent.tcns[ground.task] = teach.new_tcn(command.verb, ground)
            self.agent.dialogue.clear()
            self._mention(bound)
            self.agent.discourse.push(Segment(Purpose.EXECUTE_TASK, Satisfaction.ACTION_EVENT,
                                              ground))
            self.agent.executor.start(ground)
        return commit

    def _subtask_op(self, command: Command, bound: Bound) -> Op:
        """A subtask the instructor gives; it may not be a task already being done."""
        op = self._task_op(command, bound)
        active = {s.task for s in self.agent.executor.stack}
        if op.task in active:
            raise DialogueError(
                f"I'm already doing {command.verb}; tell me a step of the current task.",
                text=command.text)
        return op

    def _task_op(self, command: Command, bound: Bound) -> Op:
        verb = command.verb
        if verb in _NOT_TASKS:
            raise InputError(f'I don\'t know how to "{verb}" something.',
                             hint=f'Did you mean "{_NOT_TASKS[verb]}"?', text=command.text)
        innate = BY_WORD.get(verb)
        handle = innate.handle if innate else f"{verb}1"
        args: list[Arg] = []
        if command.object is not None:
            args.append(Arg("arg1", f"#{bound.add(self._resolve(command.object))}"))
        constant = _constant(command)
        if constant is not None:
            args.append(Arg("arg1", constant))
        if command.destination is not None:
            target = self._resolve(command.destination.target)
            args.append(Arg("arg2", f"#{bound.add(target)}", command.destination.relation))
        if command.until is not None:
            subject = f"#{bound.add(self._resolve(command.until.subject))}"
            args.append(Arg("until", subject, command.until.name))
        op = Op(handle, tuple(args))
        self._check_signature(op, command)
        return op

    def _check_signature(self, op: Op, command: Command) -> None:
        tcn = self.agent.tcns.get(op.task)
        if tcn is None:
            return
        expected = set(tcn.signature())
        given = {a.role for a in op.args}
        if innate := BY_WORD.get(command.verb):
            allowed = [{a.role for a in v.op.args} for v in innate.variants]
            if given in allowed:
                return
        elif given == expected:
            return
        word = tcn.word
        if "arg1" in expected and "arg1" not in given:
            raise DialogueError(f"What should I {word}?", text=command.text)
        if "arg2" in expected and "arg2" not in given:
            raise DialogueError(f"Where should I {word} it?", text=command.text,
                                hint=f'Say where, e.g. "{word.capitalize()} the mug onto the '
                                     'table."')
        extra = f" {command.destination.relation} something" if command.destination else ""
        raise DialogueError(f"I don't know how to {word} something{extra}.",
                            text=command.text)

    # ---- answers to questions -----------------------------------------------------------
    def _next_goal(self, message: Message) -> Commit:
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if isinstance(message, GoalDescription):
            bound = Bound()
            predicates = [self._predicate(p, bound) for p in message.predicates]

            def learn_goal() -> None:
                facts = [self._materialize_fact(f, bound) for f in predicates]
                node = teach.learn_goal(tcn, segment.goal, segment.op, facts,
                                        self._words(bound), message.only)
                self._mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.select_goal(segment, node)
            return learn_goal
        if isinstance(message, Done):
            def learn_end() -> None:
                teach.learn_terminal(tcn, segment.goal)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            return learn_end
        if isinstance(message, Command):
            bound = Bound()
            sub = self._subtask_op(message, bound)

            def learn_step() -> None:
                ground = self._materialize(sub, bound)
                self._ensure_tcn(message.verb, ground)
                node, step = teach.learn_procedural_goal(tcn, segment.goal, segment.op,
                                                         ground, self._words(bound))
                self._mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.compile_subtask(tcn, step, ground)
                self.agent.executor.select_goal(segment, node)
                self.agent.executor.instructed_subtask(segment, ground)
            return learn_step
        raise DialogueError("I asked for the next goal or subtask.", text=_text(message),
                            examples=("The goal is that the fork is on the table.",
                                      "Pick up the fork.", "You are done."))

    def _next_subtask(self, message: Message) -> Commit:
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if isinstance(message, Command):
            bound = Bound()
            sub = self._subtask_op(message, bound)

            def learn_step() -> None:
                ground = self._materialize(sub, bound)
                self._ensure_tcn(message.verb, ground)
                step = teach.learn_subtask(tcn, segment.goal, segment.op, ground,
                                           self._words(bound))
                self._mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.compile_subtask(tcn, step, ground)
                self.agent.executor.instructed_subtask(segment, ground)
            return learn_step
        if isinstance(message, Done):
            def give_up() -> None:
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.finish(segment)
            return give_up
        raise DialogueError(f"I asked what to do next for {tcn.word}.", text=_text(message),
                            examples=("Pick up the fork.", "Open the fridge."))

    # ---- referents ----------------------------------------------------------------------
    def _resolve(self, np: NounPhrase) -> Referent:
        return self.agent.resolver.resolve(np)

    def _predicate(self, p: GoalPredicate, bound: Bound) -> Fact:
        subject = f"#{bound.add(self._resolve(p.subject))}"
        if p.object is not None:
            if p.negated:
                raise InputError("I can't learn a goal that a relation does not hold yet.",
                                 text=p.subject.text)
            return Fact(p.name, (subject, f"#{bound.add(self._resolve(p.object))}"))
        name = COMPLEMENT.get(p.name, p.name) if p.negated else p.name
        return Fact(name, (subject,))

    def _materialize(self, op: Op, bound: Bound) -> Op:
        self._create(bound)
        return Op(op.task, tuple(Arg(a.role, _handle(a.value, bound), a.relation)
                                 for a in op.args))

    def _materialize_fact(self, f: Fact, bound: Bound) -> Fact:
        self._create(bound)
        return Fact(f.name, tuple(_handle(a, bound) for a in f.args))

    def _create(self, bound: Bound) -> None:
        for index, referent in enumerate(bound.referents):
            if index in bound.handles:
                continue
            if referent.handle is not None:
                bound.handles[index] = referent.handle
                continue
            if referent.remembered is not None:
                snapshot, remembered = referent.remembered
                if remembered.handle not in self.agent.memory:
                    self.agent.rooms.restore(remembered, snapshot.waypoint)
                    self.agent.body.anchoring.recompute_spatial()
                bound.handles[index] = remembered.handle
                continue
            same = next((bound.handles[i] for i, r in enumerate(bound.referents[:index])
                         if r.is_new and r.words == referent.words and i in bound.handles), None)
            if same is not None:
                bound.handles[index] = same
                continue
            bound.handles[index] = self._new_entity(referent)

    def _new_entity(self, referent: Referent) -> str:
        """A new entity from a description: its categories with their supercategories and
        affordances (ch. 5.1); a proper name that is not a place names a person."""
        ontology = self.agent.ontology
        words = list(referent.words)
        if referent.name is not None and not any(w in ontology for w in words):
            words.append("person")
        expanded: list[str] = []
        for word in words:
            expanded += [word, *ontology.lineage(word), *ontology.affordances(word)] \
                if word in ontology else [word]
        person = "person" in expanded
        entity = self.agent.memory.new_entity(
            EntityKind.PERSON if person else EntityKind.OBJECT, Origin.DESCRIBED,
            dict.fromkeys(expanded))
        if referent.name is not None:
            self.agent.memory.add_fact(Fact("name", (entity.handle, referent.name)))
        self.agent.memory.unseen_states(entity.handle)
        return entity.handle

    def _mention(self, bound: Bound) -> None:
        """Add the message's referents to the dialogue, the first one (the object of a command,
        the subject of a goal) last, so that it is the one "it" refers to next."""
        for index, referent in enumerate(bound.referents):
            if referent.note:
                self.agent.events.emit(Note(referent.note))
        for index in reversed(range(len(bound.referents))):
            self.agent.dialogue.mention(bound.handles[index])

    def _words(self, bound: Bound) -> dict[str, tuple[str, ...]]:
        out: dict[str, tuple[str, ...]] = {}
        for index, referent in enumerate(bound.referents):
            handle = bound.handles[index]
            out.setdefault(handle, referent.words)
        return out

    def _ensure_tcn(self, verb: str, op: Op) -> None:
        if op.task not in self.agent.tcns:
            self.agent.tcns[op.task] = teach.new_tcn(verb, op)


def _handle(value: str, bound: Bound) -> str:
    """A referent placeholder (``#2``) becomes its entity handle; constants stay."""
    return bound.handles[int(value[1:])] if value.startswith("#") else value


def _constant(command: Command) -> str | None:
    """The concept or measure argument of a command: ``left``, ``north``, ``2 meters``,
    ``right 45 degrees``, ``-1 meters`` (driving backward)."""
    measure = str(command.measure) if command.measure is not None else None
    if command.concept in ("forward", "backward"):
        if measure is None:
            return None
        return f"-{measure}" if command.concept == "backward" else measure
    if command.concept is not None and measure is not None:
        return f"{command.concept} {measure}"
    return command.concept or measure


def _text(message: Message) -> str:
    return getattr(message, "text", "")


def _idle_complaint(message: Message) -> str:
    if isinstance(message, GoalDescription):
        return "I'm not learning a task right now; give me a task first."
    if isinstance(message, Done):
        return "I'm not doing anything right now."
    if isinstance(message, YesNo | Unknown):
        return "I didn't ask anything."
    return "I can't take that in right now."
