"""Start and end clauses in the execution cycle (ch. 9.3): a task waits before it begins
(so long, or until what it names is seen to hold), and the outermost task whose end clause
holds (until, for how long, a time of day) finishes with all inside it. A base of the executor
(tasks/execution/executor.py), which gives the stack, the runtime and how tasks start and finish."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import EVENT
from rosie_cli.tasks import ends
from rosie_cli.tasks.execution.mind import Outcome
from rosie_cli.tasks.execution.pause import Pause, PauseKind
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import BEGIN_WHEN_TASK, TaskSegment, TaskStack


class Clauses:
    rt: Runtime
    stack: TaskStack

    def start(self, op: Op) -> TaskSegment:
        raise NotImplementedError

    def finish(self, segment: TaskSegment, failed: bool = False) -> None:
        raise NotImplementedError

    def _act(self, op: Op) -> Outcome:
        raise NotImplementedError

    def _end_clause_reached(self) -> bool:
        """Finish (successfully) the outermost task whose end clause holds (until, or for how
        long), and all inside it."""
        for segment in self.stack:
            if self._ended(segment):
                while self.stack.top is not segment:
                    self.finish(self.stack.top)  # type: ignore[arg-type]
                self.finish(segment)
                return True
        return False

    def _begin(self, segment: TaskSegment) -> Pause | None:
        """The task's start clause first: a wait of so long (a primitive), or, until the
        condition is seen to hold, looking at what it names and waiting for the world (the
        experimenter's change, or the instructor) like a goal that is kept."""
        op = segment.begin
        assert op is not None
        if op.task != BEGIN_WHEN_TASK:
            segment.begin = None
            self._act(op)
            self.rt.body.perceive()
            return None
        clause = op.args[0]
        if ends.holds(op, self.rt.memory.state(), self._unseeable):
            segment.begin = None
            return None
        look = Op("view1", (Arg("arg1", clause.value),))
        if Fact("visible", (clause.value,)) not in self.rt.memory.state() and \
                not segment.keeping and clause.value in self.rt.memory and \
                not self._unseeable(clause.value):  # an event is told of, not seen
            segment.keeping = True  # looks once per wait, then waits
            self.start(look).modifier = True
            return None
        return Pause(PauseKind.WAIT_TO_BEGIN, segment)

    def ending(self) -> bool:
        """Whether a task on the stack has reached its end clause (its time is up)."""
        return any(self._ended(segment) for segment in self.stack)

    def _ended(self, segment: TaskSegment) -> bool:
        clock = ends.Clock(self.rt.body.now_s, self.rt.body.sensors.seconds_of_day())
        return ends.holds(segment.op, self.rt.memory.state(), self._unseeable) or \
            ends.time_is_up(segment.op, segment.started_s, clock)

    def _unseeable(self, handle: str) -> bool:
        """An event (the meeting): what it is is what the instructor tells."""
        return self.rt.memory.has(EVENT, handle)
