"""The agent: its memories, body, task execution and dialogue, wired together.

The agent hears one sentence at a time. It parses it, interprets it in the current discourse
context (both may reject it, and then nothing has changed), commits it, and runs its tasks until
it is done, needs the instructor, or is stopped.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

from rosie_cli.events import AgentSaid, Anchored, EventLog
from rosie_cli.grammar.lexicon import Lexicon, WordClass
from rosie_cli.interaction import templates
from rosie_cli.interaction.corrections import remember_turn
from rosie_cli.interaction.discourse import DiscourseStack, Purpose, Satisfaction, Segment
from rosie_cli.interaction.goal_words import next_goal_question
from rosie_cli.interaction.interpret import Interpreter
from rosie_cli.interaction.interrupts import Aside
from rosie_cli.interaction.pupil import Checkpoint, Pupil  # Checkpoint re-exported (session.py)
from rosie_cli.interaction.reference import Dialogue, Resolver
from rosie_cli.interaction.trouble import Words, english_verbs
from rosie_cli.memory.anchoring import Anchoring
from rosie_cli.memory.discrepancy import EXACT, NOISY
from rosie_cli.memory.episodic import EpisodicMemory, Moment
from rosie_cli.memory.ontology import Ontology
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.rooms import RoomContext
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import NAME_KEY, Building, Edge, SemanticEdges
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.execution.body import Body, Robot, Sensors
from rosie_cli.tasks.execution.decisions import DecisionLog
from rosie_cli.tasks.execution.executor import Executor, Pause, PauseKind
from rosie_cli.tasks.execution.mind import Mind
from rosie_cli.tasks.execution.runtime import AgentConfig, Runtime
from rosie_cli.tasks.execution.stack import TaskSegment, TaskStack
from rosie_cli.tasks.innate import INNATE_TASKS
from rosie_cli.tasks.innate.base import build_rules, build_tcn
from rosie_cli.tasks.learning.taught import subtask_proposal
from rosie_cli.tasks.tcn import TaskConceptNetwork
from rosie_cli.tasks.untaught import rules_about, untaught
from rosie_cli.world.types import KnownMap

if TYPE_CHECKING:
    from rosie_cli.grammar.parser import SentenceParser

INNATE_HANDLES = frozenset(t.handle for t in INNATE_TASKS)


class Agent:
    def __init__(self, robot: Robot, sensors: Sensors, lexicon: Lexicon, ontology: Ontology,
                 config: AgentConfig, rng: random.Random, events: EventLog,
                 interrupted: Callable[[], bool], known_map: KnownMap | None = None) -> None:
        self.config = config
        self.events = events
        self.lexicon = lexicon
        self._lexicon_base = lexicon
        self.ontology = ontology
        self._parser: SentenceParser | None = None  # made when first needed (lark)
        #: words taught as verbs of new tasks (word -> task word), saved with the knowledge
        self.verbs: dict[str, str] = {}
        #: the instructions that taught something, each with what was known before it
        self.taught: list[tuple[str, Checkpoint]] = []
        #: the instruction each learned rule was learned in (this session's rules)
        self.learned_in: dict[str, str] = {}
        self.undid = False
        self._make_memories(robot, sensors, known_map)
        self.rules = RuleStore()
        self.tcns: dict[str, TaskConceptNetwork] = {}
        self._know_innate_tasks()
        self.describer = templates.Describer(self.memory, lexicon.classes[WordClass.COLOR].values(),
                                             lexicon.classes[WordClass.MODIFIER].values())
        self.words = Words(self.describer, english_verbs(lexicon.classes[WordClass.VERB],
                                                         lexicon.phrasal_verbs), self.tcns,
                           frozenset(lexicon.classes[WordClass.NOUN].values()))
        self._make_runtime(rng, interrupted)
        self._wire_body()

    def _make_memories(self, robot: Robot, sensors: Sensors, known_map: KnownMap | None
                       ) -> None:
        """Working and episodic memory, the building known, the rooms, and the body."""
        self.memory = WorkingMemory(self.ontology)
        self.episodic = EpisodicMemory()
        self.building = Building(known_map) if known_map is not None else None
        self.rooms = RoomContext(self.memory, self.episodic, self.task_entities)
        constants = NOISY if sensors.noisy else EXACT
        self.body = Body(robot, sensors, self.memory,
                         Anchoring(self.memory, self.ontology, self.rooms, self.config.anchoring,
                                   constants, sensors))

    def _make_runtime(self, rng: random.Random, interrupted: Callable[[], bool]) -> None:
        """The runtime and executor, the dialogue's stores and interpretation, and the mind."""
        runtime = Runtime(self.memory, self.rules, self.tcns, self.body, self.events,
                          self.describer.op, self.config, rng, self.building, voice=self.words,
                          interrupted=interrupted)
        self.runtime = runtime
        self.executor = Executor(runtime, interrupted)
        self.discourse = DiscourseStack()
        self.dialogue = Dialogue()
        self.resolver = Resolver(self.memory, self.dialogue, rng, self.describer.entity,
                                 self.episodic)
        self.interpreter = Interpreter(self)
        self.edges = SemanticEdges()
        modifiers = frozenset(self.lexicon.classes[WordClass.MODIFIER].values())
        self.mind = Mind(self.memory, self.ontology, self.edges, self.episodic, self.rooms,
                         modifiers, self._renamed, self.body.anchoring.recompute_spatial)
        runtime.mind = self.mind
        runtime.modifiers = modifiers

    def _wire_body(self) -> None:
        """What the body tells when it perceives, and how it says what it sees."""
        self.body.perceived = self._record_moment
        self.body.describe = self.describer.sentence
        self.body.describe_short = self.describer.entity
        events = self.events
        self.body.on_repair = lambda r: events.emit(Anchored(r.kind.value, r.text()))

    @property
    def parser(self) -> SentenceParser:
        """The current lexicon's parser, made (and lark imported) on first use."""
        if self._parser is None:
            from rosie_cli.grammar.parser import SentenceParser
            self._parser = SentenceParser(self.lexicon)
        return self._parser

    def _know_innate_tasks(self) -> None:
        for task in INNATE_TASKS:
            self.tcns[task.handle] = build_tcn(task)
            self.rules.extend(build_rules(task, self.config.variant))

    def wake(self) -> None:
        """Learn the building's map, then look around once, so what is in the open is
        confirmed."""
        if self.building is not None:
            self.rooms.learn_map(self.building, self.ontology)
            self._offices(self.building)
        self.body.look_around()

    def _offices(self, building: Building) -> None:
        """The map names whose office a room is ("Alice's office"): long-term knowledge the
        find task's long-term strategy recalls."""
        for place in building.places.values():
            owner, _, rest = (place.name or "").partition("'s ")
            if rest == "office" and owner:
                self.edges.give(Edge(NAME_KEY + owner, "office", NAME_KEY + (place.name or "")))

    def task_entities(self) -> set[str]:
        """Entities the current tasks use: kept in mind when the robot leaves a room."""
        out = set(self.dialogue.mentioned)
        for segment in self.executor.stack:
            out.update(segment.op.entities())
            out.update(a for d in segment.desired for a in d.args)
            out.update(a.value for op in segment.plan for a in op.args)  # what it plans with
        out.update(f.args[0] for f in self.memory.state().named("grabbed"))
        return out

    def hear(self, text: str) -> None:
        """Take in one instructor sentence. Raises InputError (nothing changed) if it can't."""
        readings = self.parser.readings(text)
        self.body.perceive()
        commit = self.interpreter.interpret(readings)
        commit()
        # else it asked what the sentence means, or the sentence was an aside to the question
        if not self.discourse.clarifying and not isinstance(commit, Aside):
            self.resume()

    def perform(self, op: Op) -> None:
        """Do a task given as an operator, as if commanded (the benches' instructor pointing
        at what it means, where words could not tell like things apart)."""
        self.body.perceive()
        self.executor.start(op)
        self.resume()

    def learn_verbs(self, words: Iterable[str]) -> None:
        """Words taught as the verbs of new tasks: the parser knows them from now on."""
        self.verbs.update({w: w for w in words})
        self._relex()

    def _relex(self) -> None:
        self.lexicon = self._lexicon_base.with_verbs(self.verbs)
        self._parser = None

    def rules_about(self, handle: str) -> list[Rule]:
        """The learned rules of a task (in it, or proposing it)."""
        return rules_about(self.rules, handle)

    def remember_turn(self, said: str, before: Checkpoint) -> None:
        """After an instruction: if it taught something, what was known before it (for
        ``Undo.``; an undo itself is not remembered), and which rules it taught."""
        remember_turn(self, said, before)

    def forget_tasks(self, handles: Iterable[str]) -> None:
        """Forget learned tasks (their networks, rules and the verbs taught for them)."""
        words = set()
        for handle in handles:
            tcn = self.tcns.pop(handle, None)
            if tcn is None:
                continue
            words.add(tcn.word)
            for rule in self.rules_about(handle):
                self.rules.remove(rule.name)
        if any(task in words for task in self.verbs.values()):
            self.verbs = {w: t for w, t in self.verbs.items() if t not in words}
            self._relex()

    def resume(self) -> None:
        pause = self.executor.run()
        if pause.kind is PauseKind.IDLE:
            self._idle()
            return
        if pause.kind in (PauseKind.STOPPED, PauseKind.GAVE_UP):
            task = pause.segment.task if pause.segment else ""
            self.discourse.clear()
            text = templates.STOPPED if pause.kind is PauseKind.STOPPED else \
                templates.gave_up(task, pause.about)
            self.events.emit(AgentSaid(text))
            return
        segment = pause.segment
        assert segment is not None
        if pause.kind is PauseKind.KEEPING:
            self._keep(segment)
        elif pause.kind is PauseKind.WAIT_TO_BEGIN:
            self._keep(segment, self.words.waiting_to_begin(segment.begin))
        elif pause.kind is PauseKind.AWAIT_ANSWER:
            self.discourse.push(Segment(Purpose.GET_ANSWER, Satisfaction.LEARNING_EVENT,
                                        segment.op, segment.depth, pause.about))
        else:
            self._ask(pause, segment)

    def _ask(self, pause: Pause, segment: TaskSegment) -> None:
        """A question to the instructor: help to find something, the next goal or subtask,
        the next task of a to-do list."""
        if pause.kind is PauseKind.ASK_FIND_HELP and pause.about is not None:
            question = Segment(Purpose.GET_FIND_HELP, Satisfaction.LEARNING_EVENT, segment.op,
                               segment.depth, pause.about)
            self.discourse.push(question)
            self.dialogue.mention(pause.about)
            text = templates.find_help_question(self.describer.entity(pause.about),
                                                named=self.memory.name_of(pause.about) is not None)
            self.events.emit(AgentSaid(text, question.question))
            return
        if pause.kind is PauseKind.ASK_LIST_ITEM:
            purpose, text = Purpose.LEARN_LIST_ITEM, templates.LIST_ITEM_QUESTION
        elif pause.kind is PauseKind.ASK_NEXT_GOAL:
            purpose, text = Purpose.LEARN_NEXT_GOAL, self._next_goal_question(segment)
        else:
            purpose, text = Purpose.LEARN_NEXT_SUBTASK, self._next_subtask_question(segment)
        question = Segment(purpose, Satisfaction.LEARNING_EVENT, segment.op, segment.depth)
        self.discourse.push(question)
        self.events.emit(AgentSaid(text, question.question))

    def _keep(self, segment: TaskSegment, words: str | None = None) -> None:
        """The goal to keep holds (or the task waits to begin): wait for the instructor or
        the world (saying so once, and again after acting to restore it)."""
        self.discourse.push(Segment(Purpose.KEEP_GOAL, Satisfaction.LEARNING_EVENT, segment.op,
                                    segment.depth))
        if words is not None:
            if not segment.said_waiting:
                segment.said_waiting = True
                self.events.emit(AgentSaid(words))
            return
        if not segment.keeping:
            segment.keeping = True
            self.events.emit(AgentSaid(self.words.keeping(segment.op)))

    def world_changed(self) -> None:
        """The experimenter changed the world: a task keeping its goal looks (one perceptual
        update) and acts again if the goal no longer holds; otherwise nothing happens."""
        waiting = self.discourse.waiting
        if not len(self.executor.stack):  # idle: something to do whenever it is seen?
            if waiting is None and self.rules.of_kind(RuleKind.OPPORTUNISTIC):
                self.body.perceive()
                if self.executor.opportunity():
                    self.resume()
            return
        if waiting is None:
            return
        if waiting.purpose is not Purpose.KEEP_GOAL and not self.executor.ending():
            return  # a question stays asked, unless the task it is for is over (its time)
        self.discourse.pop()
        self.body.perceive()
        self.resume()

    def _next_goal_question(self, segment: TaskSegment) -> str:
        """What comes next; at an if with no else where nothing taught holds, what to do
        otherwise (naming what it was taught for)."""
        return next_goal_question(self.tcns.get(segment.task), segment, self.words)

    def _next_subtask_question(self, segment: TaskSegment) -> str:
        """What to do next; after a failure, why it cannot go on and that it can stop."""
        if segment.problem is not None:
            return self.words.stuck(segment.problem, segment.op)
        return templates.next_subtask_question(segment.task)

    def _idle(self) -> None:
        """Every task is done: a learned task's thoughts end with it; say so."""
        if self.executor.last_root not in INNATE_HANDLES:
            self.mind.forget_task()
        failed, self.executor.failed_task = self.executor.failed_task, None
        unmet, self.executor.unmet_until = self.executor.unmet_until, None
        if any(s.purpose is Purpose.EXECUTE_TASK for s in self.discourse):
            self.discourse.clear()
            if failed is not None:
                self.events.emit(AgentSaid(self.words.could_not(failed)))
            if unmet is not None:
                self.events.emit(AgentSaid(self.words.not_seen(unmet)))
            self.events.emit(AgentSaid(templates.READY))

    def _renamed(self, old: str, new: str) -> None:
        """Two entities became one (remember, recall)."""
        self.executor.rename(old, new)
        self.dialogue.mentioned = [new if h == old else h for h in self.dialogue.mentioned]

    def _record_moment(self, time_s: float) -> None:
        state = self.memory.state()
        visible = frozenset(f.args[0] for f in state.named("visible"))
        held = next((f.args[0] for f in state.named("grabbed")), None)
        here = next((f.args[0] for f in state.named("current")), None)
        self.episodic.record(Moment(time_s, self.rooms.waypoint_of(here) if here else None,
                                    visible, held))

    def compile_subtask(self, tcn: TaskConceptNetwork, node: str, ground: Op,
                        once: bool = False) -> None:
        """Learn the proposal rule of a subtask the instructor gave (ch. 6.4.2;
        ``tasks/learning/taught.py``)."""
        self.runtime.learn(subtask_proposal(tcn, node, ground, self.rules, self.memory, once))

    # ---- what answering a question reads (interaction/answers.py) ----------------------
    @property
    def decisions(self) -> DecisionLog:
        return self.executor.decisions

    @property
    def stack(self) -> TaskStack:
        return self.executor.stack

    def now_s(self) -> float:
        return self.body.now_s

    def waiting_for_instructor(self) -> bool:
        return self.discourse.waiting is not None

    def checkpoint(self) -> Checkpoint:
        """What is known now. The task networks' graphs are shared, not copied (copy on write,
        tasks/tcn_writes.py): one changed after it is copied then, once."""
        return Checkpoint({h: t.shared() for h, t in self.tcns.items()}, self.rules.snapshot(),
                          self.edges.snapshot(), dict(self.verbs), self.lexicon, self.parser)

    def restore(self, checkpoint: Checkpoint) -> None:
        """Know again exactly what was known at ``checkpoint`` (in place: the runtime and the
        words share these stores), with no task running and no question open."""
        self.executor.stack.clear()
        self.executor.failed_task = None
        self.discourse.clear()
        self.mind.forget_task()
        self.tcns.clear()
        self.tcns.update({h: t.shared() for h, t in checkpoint.tcns.items()})  # frozen still
        self.rules.restore(checkpoint.rules)
        self.edges.restore(checkpoint.edges)
        self.verbs = dict(checkpoint.verbs)
        self.lexicon, self._parser = checkpoint.lexicon, checkpoint.parser

    def stop(self) -> None:
        """Stop every task (used when the person interrupts)."""
        if len(self.executor.stack):
            begun = [segment.task for segment in self.executor.stack]
            self.executor.abandon()
            self.discourse.clear()
            empty = untaught(begun, self.tcns, self.rules)
            words = sorted(self.tcns[h].word for h in empty)
            self.forget_tasks(empty)
            self.events.emit(AgentSaid(templates.STOPPED))
            if words:
                self.events.emit(AgentSaid(templates.not_kept(words)))


if TYPE_CHECKING:
    def _a_pupil(agent: Agent) -> Pupil:
        """mypy checks here that an Agent is everything the interaction takes of it
        (``interaction/pupil.py``), member by member and type by type."""
        return agent
