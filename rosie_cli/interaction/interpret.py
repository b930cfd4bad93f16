"""Interpreting a message in the context of the discourse (ch. 4.2.2).

Interpretation happens in two phases: first every referring expression is resolved and the
message is checked against what the agent is doing and what the task looks like (this may
raise an :class:`InputError`, and then nothing has changed); then the accepted message is
committed: new entities are created, the TCN is extended, the task stack is changed.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError, InputError, Span
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import (
    Answer,
    Command,
    Conditional,
    Done,
    DropStep,
    ForEach,
    GoalCorrection,
    GoalDescription,
    ListEnd,
    ListStart,
    Message,
    NewVerb,
    Opportunistic,
    Question,
    RepeatEnd,
    RepeatStart,
    Statement,
    Unknown,
    YesNo,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.answers import Answers
from rosie_cli.interaction.avoid import avoid_pattern, is_negative
from rosie_cli.interaction.blocks import TEACHING, Blocks
from rosie_cli.interaction.branches import holds
from rosie_cli.interaction.clarify import Clarifier, Unclear
from rosie_cli.interaction.corrections import Corrections
from rosie_cli.interaction.discourse import Purpose, Satisfaction, Segment
from rosie_cli.interaction.formulations import Formulations
from rosie_cli.interaction.goal_corrections import GoalCorrections
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.interrupts import Aside, Interrupts
from rosie_cli.interaction.loops import Loops
from rosie_cli.interaction.opportunities import standing
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.interaction.reference import Referent
from rosie_cli.interaction.starts import with_start
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.working import EntityKind, Origin
from rosie_cli.tasks import teach
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.innate import BY_HANDLE
from rosie_cli.tasks.innate.communication import MESSAGE
from rosie_cli.tasks.tcn import START, GoalMode

Commit = Callable[[], None]



class Interpreter:
    def __init__(self, agent: Pupil) -> None:
        self.agent = agent
        self.g = Grounder(agent)
        self.clarifier = Clarifier(agent, self._interpret, self.interpret)
        self.loops = Loops(agent, self.g)
        self.formulations = Formulations(agent, self.g, self._statement, self._subtask_op)
        self.branches = Blocks(agent, self.g, self._goal_facts, self._kinds, self._subtask_op)
        self.interrupts = Interrupts(agent, self.g, self._next_goal, self._subtask_op)
        self.corrections = Corrections(agent, self.clarifier)
        self.answers = Answers(agent)
        self.goal_corrections = GoalCorrections(agent)

    # ---- entry --------------------------------------------------------------------------
    def interpret(self, readings: list[Message]) -> Commit:
        """The commit of the first reading that makes sense here; a reading that cannot be
        taken without asking which is meant is asked about."""
        waiting = self.agent.discourse.waiting
        errors: list[InputError] = []
        for message in readings:
            try:
                return self._interpret(message, waiting)
            except Unclear as unclear:
                return self.clarifier.ask(unclear, message, waiting)
            except InputError as error:
                errors.append(error)
        raise errors[0]

    def _interpret(self, message: Message, waiting: Segment | None) -> Commit:
        if isinstance(message, Question):  # changes nothing; a question waited on stays open
            answer = self.answers.interpret(message)
            return Aside(answer) if waiting is not None else answer
        if waiting is not None and waiting.purpose is Purpose.CLARIFY:
            return self.clarifier.answer(message, waiting)
        if isinstance(message, NewVerb):
            return self._new_verb(message, waiting)
        if isinstance(message, GoalCorrection | DropStep):
            return self.goal_corrections.interpret(message)
        if self.corrections.takes(message):
            return self.corrections.interpret(message, waiting)
        if waiting is not None and isinstance(message, Command) and message.verb == "stop" \
                and message.object is None:
            return self.agent.stop
        if isinstance(message, Opportunistic):
            return standing(self.agent, self.g, message)
        if self.interrupts.takes(message, waiting):
            return self.interrupts.interpret(message, waiting)
        if waiting is None:
            if isinstance(message, ForEach):
                return self.loops.command(message)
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
        if waiting.purpose is Purpose.GET_ANSWER:
            return self._answer(message)
        if waiting.purpose is Purpose.KEEP_GOAL:
            return self.formulations.while_keeping(message)
        if waiting.purpose is Purpose.LEARN_LIST_ITEM:
            return self.formulations.list_item(message)
        return self._next_subtask(message)

    def _new_verb(self, message: NewVerb, waiting: Segment | None) -> Commit:
        """A word no entry knows as a command's verb: offered as a new task's verb when the
        agent is ready for a new task; while it waits for an answer, an unknown word."""
        if waiting is None:
            return self.clarifier.new_verb(message, waiting)
        from rosie_cli.grammar.parser import unknown_word_error  # lark, not at start-up

        raise unknown_word_error(message.text, Span(message.start, message.end), message.word)

    # ---- the answer to a question the ask task asked (Table B.4) ------------------------
    def _answer(self, message: Message) -> Commit:
        memory = self.agent.memory
        bound = Bound(transient=True)
        if isinstance(message, YesNo):
            words: tuple[str, ...] = (MESSAGE, "yes" if message.value else "no")
        elif isinstance(message, Answer) and message.quote is not None:
            words = (MESSAGE,)
            bound.add(Referent(None, (MESSAGE,), sentence=message.quote))
        elif isinstance(message, Answer) and message.np is not None:
            words = ()
            bound.add(self.g.resolve(message.np))
        else:
            raise DialogueError("That is not an answer to the question I asked.",
                                text=_text(message), examples=("Yes.", "A water.",
                                                               '"I will be late."'))

        def answered() -> None:
            if bound.referents:
                self.g.create(bound)
                handle = bound.handles[0]
            else:
                handle = memory.new_entity(EntityKind.MESSAGE, Origin.DESCRIBED, ()).handle
                self.agent.mind.keep_for_task(handle)
            self.agent.mind.mark_answer(handle, words)
            self.agent.dialogue.mention(handle)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            top = self.agent.executor.stack.top
            if top is not None:
                self.agent.executor.answered(top)
        return answered

    # ---- telling the agent where things are ---------------------------------------------
    def _statement(self, message: Statement, acknowledge: bool = False) -> Commit:
        p = message.predicate
        if p.object is None and not p.negated and not p.always:
            return self.formulations.event_statement(message, acknowledge)
        if p.object is None or p.name not in ("in", "on") or p.negated or p.always:
            raise DialogueError("I can only be told where something is, e.g. \"The stapler "
                                "is in the copy room.\"", text=message.text)
        bound = Bound()
        for np in (p.subject, p.object):
            referent = self.g.resolve(np)
            if referent.is_new and referent.remembered is None:
                raise DialogueError(f'I don\'t know "{np.text}".', text=message.text)
            bound.add(referent)

        def tell() -> None:
            told = self.g.materialize_fact(Fact(p.name, ("#0", "#1")), bound)
            self._believe(told)
            self.agent.dialogue.mention(told.args[0])
            if acknowledge:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return tell

    def _believe(self, told: Fact) -> None:
        """Believe where something is because the instructor said so."""
        handle, target = told.args
        room = self.agent.rooms.waypoint_of(target)
        if room is None and target in self.agent.memory:
            room = self.agent.memory.entity(target).room
        self.agent.memory.tell(handle, told, room)
        self.agent.body.anchoring.recompute_spatial()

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
                ground = self.g.materialize(sub, bound)
                self.g.ensure_tcn(message.verb, ground)  # help may be a task still to learn
                self.g.mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.instructed_subtask(segment, ground)
            return go
        raise DialogueError("I asked for help finding something.", text=_text(message),
                            examples=("The stapler is in the copy room.",
                                      "Go to the kitchen.", "Unknown."))

    # ---- commands -----------------------------------------------------------------------
    def _new_task(self, command: Command) -> Commit:
        bound = Bound()
        op = with_start(self.g, command, self.g.task_op(command, bound), bound)

        def commit() -> None:
            if op.task not in BY_HANDLE:  # what earlier commands thought is done with
                self.agent.mind.forget_task(frozenset(r.handle for r in bound.referents
                                                      if r.handle is not None))
            ground = self.g.materialize(op, bound)
            if ground.task not in self.agent.tcns:
                self.agent.tcns[ground.task] = teach.new_tcn(command.verb, ground)
            self.agent.dialogue.clear()
            self.g.mention(bound)
            self.agent.discourse.push(Segment(Purpose.EXECUTE_TASK, Satisfaction.ACTION_EVENT,
                                              ground))
            self.agent.executor.start(ground)
        return commit

    def _subtask_op(self, command: Command, bound: Bound) -> Op:
        """A subtask the instructor gives; it may not be a task already being done."""
        op = with_start(self.g, command, self.g.task_op(command, bound), bound)
        active = {s.task for s in self.agent.executor.stack}
        if op.task in active:
            raise DialogueError(
                f"I'm already doing {command.verb}; tell me a step of the current task.",
                text=command.text)
        return op

    # ---- answers to questions -----------------------------------------------------------
    def _next_goal(self, message: Message) -> Commit:
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if self.branches.takes(message, segment):
            return self.branches.interpret(message, segment)
        if isinstance(message, GoalDescription):
            return self._goal(message, segment)
        if isinstance(message, Done):
            def learn_end() -> None:
                teach.learn_terminal(tcn, segment.goal)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            return learn_end
        if isinstance(message, RepeatStart):
            return self.loops.start(message, segment)
        if isinstance(message, RepeatEnd):
            return self.loops.end(message, segment)
        if isinstance(message, ForEach):
            return self.loops.each(message, segment)
        if (step := self.loops.each_step(message, segment)) is not None:
            return step
        if isinstance(message, ListStart) and message.conditions:
            return self.branches.single.to_do(message, segment)
        if isinstance(message, ListStart):
            def open_list() -> None:
                node = teach.learn_list(tcn, segment.goal)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.open_list(segment, node)
            return open_list
        if isinstance(message, Command):  # the next step, done now
            return self.branches.single.next_step(message, segment)
        raise DialogueError("I asked for the next goal or subtask.", text=_text(message),
                            examples=("The goal is that the fork is on the table.",
                                      "Pick up the fork.", "You are done."))

    def _goal(self, message: GoalDescription, segment: TaskSegment) -> Commit:
        """A goal node after the current one: to achieve, to keep ("always"), or that nothing
        be so ("no objects are on the table")."""
        tcn = self.agent.tcns[segment.task]
        bound = Bound()
        predicates, mode = self._goal_facts(message, bound)

        def learn_goal() -> None:
            facts = [self.g.materialize_fact(f, bound) for f in predicates]
            node = teach.learn_goal(tcn, segment.goal, segment.op, facts,
                                    self.g.words(bound), message.only,
                                    self._kinds(segment.op, segment.goal, facts), mode)
            self.g.mention(bound)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            self.agent.executor.select_goal(segment, node)
        return learn_goal

    def _goal_facts(self, message: GoalDescription, bound: Bound) -> tuple[list[Fact], GoalMode]:
        """The facts of a goal and how they are to hold: achieved, kept ("always"), or none
        of them ("no objects are on the table")."""
        mode = GoalMode.AVOID if is_negative(message) else \
            GoalMode.MAINTAIN if message.maintain else GoalMode.ACHIEVE
        predicates = avoid_pattern(self.g, message, bound) if mode is GoalMode.AVOID \
            else [self.g.predicate(p, bound) for p in message.predicates]
        return predicates, mode

    def _kinds(self, op: Op, after: str, goal: list[Fact]) -> tuple[Fact, ...]:
        """What the first goal of a task is for: a person or a place among the arguments it
        is about (delivering to Alice is not delivering to the main office: another goal;
        where a radio is fetched from is not what fetching it brings about)."""
        if after != START:
            return ()
        memory = self.agent.memory
        mentioned = {a for f in goal for a in f.args}
        out = []
        for arg in (a for a in op.args if a.value in mentioned):
            for kind in ("person", "location"):
                if arg.value in memory and memory.has(kind, arg.value):
                    out.append(Fact(kind, (arg.value,)))
        return tuple(out)

    def _next_subtask(self, message: Message) -> Commit:
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if isinstance(message, Command | Conditional):
            command = message.command if isinstance(message, Conditional) else message
            bound = Bound()
            sub = self._subtask_op(command, bound)
            condition = [f for c in message.conditions for f in self.g.condition(c, bound)] \
                if isinstance(message, Conditional) else []

            def learn_step() -> None:
                ground = self.g.materialize(sub, bound)
                when = tuple(self.g.materialize_fact(f, bound) for f in condition)
                self.g.ensure_tcn(command.verb, ground)
                step = teach.learn_subtask(tcn, segment.goal, segment.op, ground,
                                           self.g.words(bound), when)
                self.g.mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.compile_subtask(tcn, step, ground)
                if holds(when, self.agent.memory.state()):
                    self.agent.executor.instructed_subtask(segment, ground)
                else:
                    self.agent.events.emit(AgentSaid(templates.NOTED))
            return learn_step
        if isinstance(message, Done):
            def give_up() -> None:
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.executor.finish(segment)
            return give_up
        raise DialogueError(f"I asked what to do next for {tcn.word}.", text=_text(message),
                            examples=("Pick up the fork.", "Open the fridge."))


def _text(message: Message) -> str:
    return getattr(message, "text", "")


def _idle_complaint(message: Message) -> str:
    if isinstance(message, GoalDescription | TEACHING):
        return "I'm not learning a task right now; give me a task first."
    if isinstance(message, Done):
        return "I'm not doing anything right now."
    if isinstance(message, ListStart | ListEnd):
        return "I'm not learning a task right now; give me a task first."
    if isinstance(message, RepeatStart | RepeatEnd | ForEach):
        return "I can only learn a loop as a step of a task I'm learning; give me a task first."
    if isinstance(message, YesNo | Unknown | Answer):
        return "I didn't ask anything."
    return "I can't take that in right now."
