"""Where a task's thing is to come from ("Fetch a radio from the eastern sentry-post."): a thing
not seen yet is believed to be in the place it is to come from once the task starts, whether
the instructor says it or a learned task's step does; so that belief is no precondition of the
task (tasks/learning/learning.py)."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.rooms import WAYPOINT
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.memory.working import EntityKind, WorkingMemory

FROM, IN = "from", "in"


def believe_source(memory: WorkingMemory, op: Op) -> bool:
    """"Fetch a radio from the eastern sentry-post": a thing not seen yet is believed to be in
    the place it is to come from, whether the instructor says it or a learned task's step
    does. Returns whether the belief changed."""
    told = source_fact(op)
    if told is None:
        return False
    thing, source = told.args
    if thing not in memory or source not in memory or memory.has(S.CONFIRMED.value, thing) \
            or memory.entity(source).kind is not EntityKind.LOCATION:
        return False
    room = next((f.args[1] for f in memory.state().named(WAYPOINT) if f.args[0] == source),
                None)
    memory.tell(thing, told, room)
    return True


def source_fact(op: Op) -> Fact | None:
    """What starting ``op`` makes believed of its thing's place ("from the supply room": in
    it), so no precondition of the task: None when it has no source."""
    source = next((a for a in op.args if a.relation == FROM), None)
    thing = op.arg("arg1")
    return Fact(IN, (thing.value, source.value)) if source and thing else None
