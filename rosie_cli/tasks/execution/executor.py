"""The execution cycle (Algorithm 1, ch. 6.2.3) over an explicit task stack.

Each cycle makes one decision for the task on top of the stack: if its goal is satisfied, select
the next goal (learning retrospectively about the one just achieved); otherwise choose a subtask
and either send it to the motor system (a primitive) or push it. The cycle runs until the stack
is empty, the agent needs the instructor, or it is stopped. Every decision can be interrupted,
and an instruction has a bounded number of decisions, so no task runs forever.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.events import AgentSaid, Note, TaskEnded, TaskStarted
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import BLOCKS
from rosie_cli.tasks import ends
from rosie_cli.tasks.execution.begin import begin_of, not_yet, repetitions
from rosie_cli.tasks.execution.clause_cycle import Clauses
from rosie_cli.tasks.execution.decide import Choice, Decider, How
from rosie_cli.tasks.execution.decisions import DecisionLog
from rosie_cli.tasks.execution.goals import GoalGraph
from rosie_cli.tasks.execution.mind import Outcome
from rosie_cli.tasks.execution.opportunism import opportunity
from rosie_cli.tasks.execution.pause import Pause, PauseKind
from rosie_cli.tasks.execution.procedures import Procedures
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import Problem, TaskSegment, TaskStack
from rosie_cli.tasks.goaltest import goal_holds, goal_test, unseen_evidence
from rosie_cli.tasks.innate import BY_HANDLE, BY_PRIMITIVE, is_primitive
from rosie_cli.tasks.innate.base import executed_fact
from rosie_cli.tasks.innate.checks import failed_check
from rosie_cli.tasks.innate.communication import ASK_PRIMITIVE
from rosie_cli.tasks.innate.finding import ASK_HELP, RETRY_ELSEWHERE
from rosie_cli.tasks.innate.hooks import Step, finished_fact
from rosie_cli.tasks.learning.learning import Episode
from rosie_cli.tasks.learning.retrospect import Retrospection
from rosie_cli.tasks.loops import loop_limit
from rosie_cli.tasks.sources import believe_source
from rosie_cli.tasks.tcn import START, TERMINAL
from rosie_cli.world.types import Failure

#: Subtasks after which the robot is somewhere else.
MOVED = frozenset({"go-to-location1", "go-to-waypoint1"})


class Executor(Clauses):
    def __init__(self, runtime: Runtime, interrupted: Callable[[], bool]) -> None:
        self.rt = runtime
        self.stack = TaskStack()
        self.goals = GoalGraph(runtime)
        self.decider = Decider(runtime)
        self.decisions = DecisionLog()
        self.retro = Retrospection(runtime, self.decider)
        self.procedures = Procedures(runtime)
        self.interrupted = interrupted
        #: the instructed task that failed last, and why
        self.failed_task: Problem | None = None
        #: the end clause of the instructed task that ended last without it holding ("Scan
        #: until the stapler is visible." that never saw it)
        self.unmet_until: Arg | None = None
        #: the task last instructed at the top of the stack
        self.last_root: str | None = None
        self._renamed: dict[str, str] = {}
        #: the last command that failed, since the last one that succeeded
        self._cause: Problem | None = None
        #: opportunistic tasks started, each once
        self.seized: set[Op] = set()
        #: the task whose loop went round too often (ch. 9.5)
        self.looped: str | None = None

    # ---- entry points -------------------------------------------------------------------
    def start(self, op: Op) -> TaskSegment:
        if not len(self.stack):
            self.last_root = op.task
        segment = self.stack.push(op)
        segment.label = self.rt.label(op)
        segment.started_s = self.rt.body.now_s
        segment.begin = begin_of(op, self.rt.body.sensors.seconds_of_day())
        segment.again = repetitions(op) - 1
        not_yet(self.rt.memory, op)
        if believe_source(self.rt.memory, op):
            self.rt.body.anchoring.recompute_spatial()
        self.rt.events.emit(TaskStarted(segment.depth, segment.label))
        return segment

    def run(self) -> Pause:
        budget = self.rt.config.max_decisions
        self.looped = None
        while True:
            top = self.stack.top
            if top is None:
                return Pause(PauseKind.IDLE)
            if self.interrupted():
                self.abandon()
                return Pause(PauseKind.STOPPED, top)
            if budget <= 0 or self.looped is not None:
                outermost = self._outermost(top)
                config = self.rt.config
                why = loop_limit([s.task for s in self.stack if s.loops], self.looped,
                                 config.max_decisions, config.max_loop_rounds)
                self.abandon()
                return Pause(PauseKind.GAVE_UP, outermost, why)
            budget -= 1
            if self.opportunity():
                continue
            top.decisions += 1
            pause = self._cycle(top)
            if self.interrupted() and self.stack.top is not None:  # asked to stop meanwhile
                self.abandon()
                return Pause(PauseKind.STOPPED, top)
            if pause is not None:
                return pause

    def _outermost(self, top: TaskSegment) -> TaskSegment:
        return next(iter(self.stack), top)

    def abandon(self) -> list[TaskSegment]:
        """Stop every task on the stack, innermost first."""
        popped = self.stack.clear()
        for segment in popped:
            self.rt.events.emit(TaskEnded(segment.depth, segment.label, failed=True))
        return popped

    # ---- the cycle ----------------------------------------------------------------------
    def _cycle(self, segment: TaskSegment) -> Pause | None:
        if segment.begin is not None:
            return self._begin(segment)
        if self._end_clause_reached():
            return None
        if segment.decisions == 1 and not segment.executed:
            failure = failed_check(segment.op, self.rt.memory.state())
            if failure is not None:  # not a person to give to; only a description to ask
                segment.last_failure = failure
                segment.problem = Problem(segment.op, failure)
                self.finish(segment, failed=True)
                return None
        if self._satisfied(segment):
            return self._goal_holds(segment)
        step = self.procedures.step(segment)
        if step is Step.FINISHED:
            segment.done.add(finished_fact(segment.task))
            return None
        if step in (Step.FAILED, Step.TIMED_OUT):
            if step is Step.TIMED_OUT:
                segment.last_failure = Failure.NEVER_HAPPENED
                segment.problem = Problem(segment.op, Failure.NEVER_HAPPENED)
            self.finish(segment, failed=True)
            return None
        choice = Choice(step, How.PROCEDURE) if step is not None else \
            self.decider.choose(segment)
        if choice is None:
            return Pause(PauseKind.ASK_NEXT_SUBTASK, segment)
        if choice.op.task == ASK_HELP:
            self._completed(segment, choice.op)
            return Pause(PauseKind.ASK_FIND_HELP, segment, choice.op.args[0].value)
        return self.perform(segment, choice)

    def _goal_holds(self, segment: TaskSegment) -> Pause | None:
        """The goal holds as far as is known: look at what it depends on and is not seen
        yet; else keep it (a goal kept), ask for the next item of a list, or go on."""
        check = unseen_evidence(segment, self.rt.state_with(segment.context()),
                                self.decider.space(segment).proposals)
        if check is not None:
            self.perform(segment, Choice(check, How.INNATE))
            return None
        if self.goals.kept(segment):
            return Pause(PauseKind.KEEPING, segment)
        if segment.listing is not None:
            return Pause(PauseKind.ASK_LIST_ITEM, segment)
        return self._advance(segment)

    def opportunity(self) -> bool:
        """Start an opportunistic task whose conditions hold now (ch. 9.4.4), once for each
        situation: it interrupts the current task, which resumes after it; it is no step of
        that task, so retrospective learning ignores it."""
        found = opportunity(self.rt, self.seized, {s.op for s in self.stack})
        if found is None:
            return False
        situation, op = found
        self.seized.add(situation)
        self.start(op).modifier = True
        return True

    def open_list(self, segment: TaskSegment, node: str, taken: bool = True) -> None:
        """A to-do list begins: its tasks come one by one until its end (``taken``: the task
        goes there now; not, when the list is on a branch whose condition does not hold)."""
        segment.listing = node
        if taken:
            self.select_goal(segment, node)

    def list_item(self, segment: TaskSegment, op: Op) -> bool:
        """A task of the list being taught: it is part of the goal now, and done next, if the
        task is at the list (returns whether it is)."""
        if segment.goal != segment.listing:
            return False
        segment.desired = self.goals.elaborate(segment, segment.goal)
        segment.goal_test = goal_test(segment.desired, self.rt.memory.state(),
                                      self.goals.mode(segment, segment.goal))
        self.instructed_subtask(segment, op)
        return True

    def _satisfied(self, segment: TaskSegment) -> bool:
        if segment.goal == START:
            return True
        state = self.rt.state_with(segment.context())
        return goal_holds(segment.desired, state, segment.mode)

    def _advance(self, segment: TaskSegment) -> Pause | None:
        look = self.goals.look_first(segment)
        if look is not None:  # what the next goal depends on is seen first, as no step
            self.start(look).modifier = True
            return None
        self.retro.after_goal(segment)
        node = self.goals.next_goal(segment)
        if node is None:
            return Pause(PauseKind.ASK_NEXT_GOAL, segment)
        if node == TERMINAL:
            self.finish(segment)
            return None
        self.select_goal(segment, node)
        return None

    def select_goal(self, segment: TaskSegment, node: str, given: Op | None = None) -> None:
        """``given``: the step the instructor just gave for it (its goal is about that)."""
        if self.goals.loop_round(segment, node) > self.rt.config.max_loop_rounds:
            self.looped = segment.task
        desired = self.goals.elaborate(segment, node, given)
        segment.new_goal(node, desired)
        segment.goal_test = goal_test(desired, self.rt.memory.state(),
                                      self.goals.mode(segment, node))
        if segment.start_state is None:
            segment.start_state = self.rt.state_with(segment.context())

    def perform(self, segment: TaskSegment, choice: Choice) -> Pause | None:
        """Do a subtask: remember the decision, then act or push it."""
        state = self.rt.state_with(segment.context())
        segment.keeping = False  # it acts: when its goal holds again, it says it keeps it
        chosen_by_rule = choice.how in (How.INNATE, How.POLICY, How.PROCEDURE, How.STEP)
        segment.episodes.append(Episode(state, choice.op, chosen_by_rule))
        self.decisions.record(segment, choice)
        segment.deciding = (self.rt.memory.state(), choice.op)
        if is_primitive(choice.op.task):
            return self._primitive(segment, choice.op, counted=choice.how is not How.PROCEDURE)
        self.start(choice.op)
        return None

    def _primitive(self, segment: TaskSegment, op: Op, counted: bool = True) -> Pause | None:
        self._renamed.clear()
        result = self._act(op)
        decided, op = op, op.renamed(self._renamed)  # it may have merged its own arguments
        repeats = segment.executed.count(op) + 1
        if result.ok and counted and repeats >= self.rt.config.max_repeats:
            segment.episodes.pop()
            self._failed(segment, op, "doing it again changed nothing", final=True)
        elif result.ok and op.task == ASK_PRIMITIVE:
            segment.awaiting = op  # done when the answer comes
            return Pause(PauseKind.AWAIT_ANSWER, segment, op.args[0].value)
        elif result.ok:
            self._cause = None
            self._completed(segment, op, decided)
        else:
            segment.episodes.pop()
            segment.last_failure = result.failure
            segment.problem = Problem(op, result.failure, result.blocker, result.obstructed)
            self._cause = segment.problem
            self._failed(segment, op, result.detail or (result.failure.value
                                                         if result.failure else "failed"))
        return None

    def _act(self, op: Op) -> Outcome:
        """A primitive: the robot's motor command, or an operation of the mind."""
        innate = BY_PRIMITIVE.get(op.task)
        if innate is not None and innate.mental and self.rt.mind is not None:
            return self.rt.mind.perform(op)
        result = self.rt.body.execute(op)
        said, self.rt.body.said = self.rt.body.said, None
        if said and result.ok:
            self.rt.events.emit(AgentSaid(said))
        blocker = self.rt.body.handle_of(result.blocker)
        if blocker is not None and op.args and self.rt.voice is not None and \
                Fact(BLOCKS, (blocker, op.args[0].value)) in self.rt.memory.state():
            self.rt.events.emit(AgentSaid(self.rt.voice.obstructed(blocker, op.args[0].value)))
        return Outcome(result.ok, result.detail or "", result.failure, blocker,
                       result.blocker is not None)

    def answered(self, segment: TaskSegment) -> None:
        """The answer to the question the ask task asked came: its primitive is done."""
        if segment.awaiting is not None:
            self._completed(segment, segment.awaiting)
            segment.awaiting = None

    def rename(self, old: str, new: str) -> None:
        """Two entities became one (remember, recall): every task refers to the one left."""
        for segment in self.stack:
            segment.rename(old, new)
        self._renamed[old] = new

    def finish(self, segment: TaskSegment, failed: bool = False) -> None:
        """Pop a task that reached its terminal goal (or failed) and tell its parent; a task
        to be done again starts again (its arguments the same)."""
        self.stack.pop()
        if not failed:
            self.retro.after_task(segment)
        self.rt.events.emit(TaskEnded(segment.depth, segment.label, failed))
        if segment.again > 0 and not failed:  # its start clause was waited for once
            restart = self.start(segment.op)
            restart.again, restart.begin = segment.again - 1, None
            return
        if segment.then and not failed:  # a for-each command: the next thing's instance
            self.start(segment.then[0]).then = segment.then[1:]
            return
        parent = self.stack.top
        if segment.modifier and parent is not None:  # part of the start clause, no step
            return
        inner = segment.problem or Problem(segment.op, segment.last_failure)
        if inner.failure is None and inner.blocker is None and self._cause is not None:
            # it failed for no reason of its own (a step it gave up on): the last command
            # that failed says why
            inner = self._cause.of(inner.op)
        if parent is None:
            self.failed_task = inner.of(segment.op) if failed else None
            clause = segment.op.arg("until") or segment.op.arg(ends.UNTIL_TIME)
            self.unmet_until = clause if clause is not None and not failed and \
                not self._ended(segment) else None
            return
        if failed:
            parent.episodes.pop()
            parent.problem = inner.of(segment.op)
            self._failed(parent, segment.op, "the subtask failed")
        else:
            self._completed(parent, segment.op, segment.started_as)

    def _completed(self, segment: TaskSegment, op: Op, history: Op | None = None) -> None:
        """``op`` is done (as it reads now); ``history``: as it was decided, which is what
        retrospective learning replays (entities may have become one since)."""
        segment.problem = None
        if segment.instructed == op:
            segment.instructed = None
        if segment.deciding is not None and segment.deciding[1] == (history or op):
            segment.done_from.setdefault(segment.deciding[0], set()).add(history or op)
            segment.deciding = None
        if not is_primitive(op.task) and not self.procedures.runs(segment.task) and \
                segment.executed.count(op) + 1 >= self.rt.config.max_repeats:
            # done again and again and the goal still not reached: it does not help here
            segment.failures[op] = self.rt.config.max_failures
        if op.task in MOVED:  # strategies tried in one place may be tried again in another
            segment.done = {f for f in segment.done if f.args[:1] and
                            f.args[0] not in RETRY_ELSEWHERE}
        segment.executed.append(history or op)
        segment.all_executed.append(history or op)
        segment.done.add(executed_fact(op))

    def _failed(self, segment: TaskSegment, op: Op, why: str, final: bool = False) -> None:
        count = segment.failures.get(op, 0) + 1
        if final:
            count = max(count, self.rt.config.max_failures)
        segment.failures[op] = count
        segment.plan.clear()
        self.rt.events.emit(Note(f"{self.rt.label(op)} did not succeed: {why}"))
        own = BY_HANDLE.get(segment.task)
        if count >= self.rt.config.max_failures and own is not None and \
                op.task == own.primitive:
            self.finish(segment, failed=True)  # its own motor command keeps failing

    # ---- instructions that change the current task --------------------------------------
    def instructed_subtask(self, segment: TaskSegment, op: Op) -> None:
        """The instructor named the next subtask: the next decision does it (or makes it
        possible first)."""
        segment.instructed = op
        segment.plan.clear()

