"""What the instructor says while a goal is kept or a to-do list is taught (ch. 8.1.2, 8.2.1):
"You are done." lets a kept goal go; a statement may be the event it waits for ("The meeting
is over.", which only the instructor can tell); a list's tasks come one by one until its end."""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import Command, Done, ListEnd, Message, Statement
from rosie_cli.interaction import templates
from rosie_cli.interaction.discourse import Satisfaction
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import EVENT
from rosie_cli.tasks import teach

Commit = Callable[[], None]


class Formulations:
    def __init__(self, agent: Pupil, grounder: Grounder,
                 statement: Callable[[Statement], Commit],
                 subtask_op: Callable[[Command, Bound], Op]) -> None:
        self.agent = agent
        self.g = grounder
        self.statement = statement
        self.subtask_op = subtask_op

    def event_statement(self, message: Statement, acknowledge: bool) -> Commit:
        """``The meeting is over.``: what is so of an event, which only the instructor can
        tell (what an until clause waits for)."""
        p = message.predicate
        referent = self.g.resolve(p.subject)
        memory = self.agent.memory
        if referent.handle is None or referent.handle not in memory or \
                not memory.has(EVENT, referent.handle):
            raise DialogueError("I can only be told where something is, or how an event I "
                                "know of is (\"The meeting is over.\").", text=message.text,
                                examples=("The stapler is in the copy room.",))
        handle = referent.handle

        def tell() -> None:
            memory.add_fact(Fact(p.name, (handle,)))
            self.agent.dialogue.mention(handle)
            if acknowledge:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return tell

    def while_keeping(self, message: Message) -> Commit:
        """While the agent keeps a goal: "You are done." lets it go (the goal leads to the
        end from now on); a statement may be what it waits for ("The meeting is over.")."""
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if isinstance(message, Done) and segment.begin is not None:
            raise DialogueError("I haven't begun yet: I wait for what you said to start on. "
                                "Say \"Stop.\" to give the task up.", text=_text(message),
                                examples=("Stop.",))
        if isinstance(message, Done):
            def let_go() -> None:
                if not tcn.successors(segment.goal):
                    teach.learn_terminal(tcn, segment.goal)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                segment.released = True  # the goal kept is let go
            return let_go
        if isinstance(message, Statement):
            tell = self.statement(message)

            def told() -> None:
                tell()
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            return told
        raise DialogueError(f"I'm keeping the goal of {tcn.word}; say \"You are done.\" when "
                            "I can stop, or \"Stop.\"", text=_text(message),
                            examples=("You are done.", "Stop."))

    def list_item(self, message: Message) -> Commit:
        """The next task of a to-do list being taught, or its end."""
        segment = self.agent.executor.stack.top
        assert segment is not None
        tcn = self.agent.tcns[segment.task]
        if isinstance(message, Done | ListEnd):
            assert segment.listing is not None
            if not tcn.steps(segment.listing):
                raise DialogueError("The list has no task yet: give me one, or say \"Stop.\"",
                                    text=_text(message), examples=("Open the door.", "Stop."))

            def close() -> None:
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                segment.listing = None  # the list is whole
            return close
        if isinstance(message, Command):
            bound = Bound()
            sub = self.subtask_op(message, bound)

            def learn_item() -> None:
                ground = self.g.materialize(sub, bound)
                self.g.ensure_tcn(message.verb, ground)
                assert segment.listing is not None
                step = teach.learn_list_item(tcn, segment.listing, segment.op, ground,
                                             self.g.words(bound))
                self.g.mention(bound)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                self.agent.compile_subtask(tcn, step, ground, once=True)
                if not self.agent.executor.list_item(segment, ground):  # a branch not taken
                    self.agent.events.emit(AgentSaid(templates.NOTED))
            return learn_item
        raise DialogueError("I asked for the next task of the list.", text=_text(message),
                            examples=("Open the door.", "End of list.", "You are done."))


def _text(message: Message) -> str:
    return getattr(message, "text", "")
