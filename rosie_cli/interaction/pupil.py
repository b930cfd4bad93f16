"""What the interaction takes of the agent: the agent as the instructor's pupil.

The interaction (this folder) reads what the instructor says against what the agent holds and
does, so it needs the agent; and the agent is built of the interaction's parts. ``Pupil`` names
exactly what the interaction uses of it, so no module here imports the agent's module
(``tests/interaction/test_pupil.py`` checks both: no such import, even for type checking, and
no member here that the interaction does not use). ``Knowing`` is the narrower part that
answering a question reads (``answers.py``: a question changes nothing). ``Checkpoint`` is what
the agent knows, taken before an instruction and put back by ``Undo.`` or after a bug.

The interaction writes only ``undid``; every other member it reads (a store it reads may be
changed in place: ``tcns[handle] = ...``), so it is a property here, which the agent's plain
attributes satisfy. mypy checks that an ``Agent`` is a ``Pupil`` (``_a_pupil`` in ``agent.py``).

Nothing of ours is imported at run time: the annotations are read only by mypy.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from rosie_cli.events import EventLog
    from rosie_cli.grammar.lexicon import Lexicon
    from rosie_cli.grammar.parser import SentenceParser
    from rosie_cli.interaction.discourse import DiscourseStack
    from rosie_cli.interaction.reference import Dialogue, Resolver
    from rosie_cli.interaction.templates import Describer
    from rosie_cli.interaction.trouble import Words
    from rosie_cli.memory.episodic import EpisodicMemory
    from rosie_cli.memory.ontology import Ontology
    from rosie_cli.memory.procedural import Rule, RuleStore
    from rosie_cli.memory.rooms import RoomContext
    from rosie_cli.memory.schema import Op
    from rosie_cli.memory.semantic import SemanticEdges
    from rosie_cli.memory.working import WorkingMemory
    from rosie_cli.tasks.execution.body import Body
    from rosie_cli.tasks.execution.decisions import DecisionLog
    from rosie_cli.tasks.execution.executor import Executor
    from rosie_cli.tasks.execution.mind import Mind
    from rosie_cli.tasks.execution.runtime import Runtime
    from rosie_cli.tasks.execution.stack import TaskStack
    from rosie_cli.tasks.tcn import TaskConceptNetwork


@dataclass(frozen=True)
class Checkpoint:
    """What the agent knows (tasks, rules, long-term edges, verbs taught), taken before an
    instruction so that a bug met while doing it leaves the knowledge as it was. Its task
    networks share their graphs with the agent's, frozen (copy on write: tasks/tcn_writes.py),
    so it is never written and can be restored again."""

    tcns: dict[str, TaskConceptNetwork]
    rules: RuleStore
    edges: dict[tuple[str, str], str]
    verbs: dict[str, str]
    lexicon: Lexicon
    parser: SentenceParser


class Knowing(Protocol):
    """What answering needs of the agent: it reads, and changes nothing."""

    @property
    def tcns(self) -> dict[str, TaskConceptNetwork]: ...

    @property
    def events(self) -> EventLog: ...

    @property
    def words(self) -> Words: ...

    @property
    def describer(self) -> Describer: ...

    @property
    def memory(self) -> WorkingMemory: ...

    @property
    def episodic(self) -> EpisodicMemory: ...

    @property
    def lexicon(self) -> Lexicon: ...

    @property
    def learned_in(self) -> dict[str, str]:
        """The instruction each learned rule was learned in (this session's rules)."""

    @property
    def decisions(self) -> DecisionLog: ...

    @property
    def stack(self) -> TaskStack: ...

    def now_s(self) -> float: ...

    def waiting_for_instructor(self) -> bool: ...


class Pupil(Knowing, Protocol):
    """What the interaction uses of the agent: what it knows and how it is taught, what it
    remembers, the dialogue, what it is doing, and the few acts the interaction asks of it."""

    # ---- what it knows, and how it was taught --------------------------------------------
    @property
    def rules(self) -> RuleStore: ...

    @property
    def ontology(self) -> Ontology: ...

    @property
    def edges(self) -> SemanticEdges: ...

    @property
    def verbs(self) -> dict[str, str]:
        """Words taught as verbs of new tasks (word -> task word)."""

    @property
    def taught(self) -> list[tuple[str, Checkpoint]]:
        """The instructions that taught something, each with what was known before it."""

    #: the last instruction was ``Undo.`` (so it is not remembered as teaching)
    undid: bool

    # ---- what it remembers and perceives ---------------------------------------------------
    @property
    def rooms(self) -> RoomContext: ...

    @property
    def body(self) -> Body: ...

    # ---- the dialogue ------------------------------------------------------------------
    @property
    def discourse(self) -> DiscourseStack: ...

    @property
    def dialogue(self) -> Dialogue: ...

    @property
    def resolver(self) -> Resolver: ...

    @property
    def parser(self) -> SentenceParser: ...

    # ---- what it is doing ----------------------------------------------------------------
    @property
    def executor(self) -> Executor: ...

    @property
    def runtime(self) -> Runtime: ...

    @property
    def mind(self) -> Mind: ...

    # ---- what the interaction asks it to do ----------------------------------------------
    def compile_subtask(self, tcn: TaskConceptNetwork, node: str, ground: Op,
                        once: bool = False) -> None: ...

    def rules_about(self, handle: str) -> list[Rule]: ...

    def forget_tasks(self, handles: Iterable[str]) -> None: ...

    def learn_verbs(self, words: Iterable[str]) -> None: ...

    def stop(self) -> None: ...

    def checkpoint(self) -> Checkpoint: ...

    def restore(self, checkpoint: Checkpoint) -> None: ...
