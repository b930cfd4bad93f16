"""End clauses (ch. 9.3, Table 9.2): when a task ends, whatever it is doing.

An end clause is an argument of the task's operator, like any other, so a step taught with one
keeps it in its TCN and proposal rule. Its roles:

- ``until``: a predicate, ``until(visible, e3)`` ("until the mug is visible"), with
  ``until-object`` for a relation's second argument ("until the mug contains water":
  ``until(contains, e3)``, ``until-object(water)``);
- ``until-time``: a time of day on the robot's clock (``"15:45"``, 24-hour): the task ends at
  its next occurrence after the task began;
- ``for``: how long (``"3 minutes"``).

A predicate end clause is also a model of its subtask (9.3.2): when the subtask is finished,
the predicate holds. :func:`clause_model` is that model, for planning and explanation, and it
is only about the subtask instance that carries the clause.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from itertools import islice

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match_all
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.vocabulary import COMPLEMENT, FOR, START_ROLES, TIMES, is_context
from rosie_cli.tasks.innate.mental import seconds

UNTIL, UNTIL_OBJECT, UNTIL_TIME = "until", "until-object", "until-time"
#: every role of an end clause: no argument a task must be taught with
END_ROLES = frozenset({UNTIL, UNTIL_OBJECT, UNTIL_TIME, FOR})
DAY_S = 24 * 3600.0
_SUBJECT, _OBJECT = "?until", "?until-object"
#: how many ways a proposal may fit that a search thinks about (a few coolers, not all cups)
_MATCHES = 8


def until_fact(op: Op) -> Fact | None:
    """The predicate of the op's until clause (``contains(e3, water)``), or None."""
    clause = op.arg(UNTIL)
    if clause is None or not clause.relation:
        return None
    other = op.arg(UNTIL_OBJECT)
    args = (clause.value,) if other is None else (clause.value, other.value)
    return Fact(clause.relation, args)


def holds(op: Op, state: State, told: Callable[[str], bool] = lambda handle: False) -> bool:
    """Whether the op's until clause holds: seen to, not remembered; of what cannot be seen
    (``told``: an event), as the instructor said."""
    predicate = until_fact(op)
    if predicate is None:
        return False
    subject = predicate.args[0]
    seen = Fact("visible", (subject,)) in state or told(subject)
    return seen and predicate in state


def seconds_to(clock: str, time_of_day_s: float) -> float:
    """Seconds from ``time_of_day_s`` to the next ``clock`` (``"15:45"``); 0 if it is now."""
    hours, minutes = (int(p) for p in clock.split(":"))
    return (hours * 3600.0 + minutes * 60.0 - time_of_day_s) % DAY_S


@dataclass(frozen=True)
class Clock:
    """What the task knows of time: seconds since the session began, and the time of day."""

    now_s: float
    time_of_day_s: float


def time_is_up(op: Op, started_s: float, clock: Clock) -> bool:
    """Whether the op's duration or time of day has come, for a task begun at ``started_s``
    (the time of day it began is the time of day now less what has passed since)."""
    elapsed = clock.now_s - started_s
    duration = op.arg(FOR)
    if duration is not None and elapsed >= seconds(duration.value):
        return True
    until = op.arg(UNTIL_TIME)
    if until is None:
        return False
    began = (clock.time_of_day_s - elapsed) % DAY_S
    return elapsed >= seconds_to(until.value, began)


#: the clauses that say when or how often a task is done, not what it brings about
_WHEN_ROLES = END_ROLES | START_ROLES | {TIMES}


def plain(op: Op) -> Op:
    """The op without its end or start clause or repetition: what the task's own models are
    about (moving the spoon onto the table at 8:15 puts it there as moving it does)."""
    if not any(a.role in _WHEN_ROLES for a in op.args):
        return op
    return Op(op.task, tuple(a for a in op.args if a.role not in _WHEN_ROLES))


def clause_model(op: Op) -> tuple[Rule, dict[str, str]] | None:
    """The until predicate as a model of the subtask that carries it (ch. 9.3.2): when it is
    finished, the predicate holds (and its opposite state no longer). Over variables, so that
    what it explains is about the subtask's arguments, not constants; with the bindings."""
    predicate = until_fact(op)
    if predicate is None:
        return None
    names = (_SUBJECT, _OBJECT)[:len(predicate.args)]
    added = Fact(predicate.name, names)
    opposite = COMPLEMENT.get(predicate.name)
    deleted = (Fact(opposite, names),) if opposite is not None and len(names) == 1 else ()
    template = Op(op.task, tuple(_template(a) for a in op.args))
    rule = Rule(RuleKind.ACTION_MODEL, f"model*{op.task}*until", Condition(), op=template,
                effects=(Effect(add=(added,), delete=deleted),))
    return rule, dict(zip(names, predicate.args, strict=True))


def _template(arg: Arg) -> Arg:
    if arg.role == UNTIL:
        return Arg(UNTIL, _SUBJECT, arg.relation)
    return Arg(UNTIL_OBJECT, _OBJECT) if arg.role == UNTIL_OBJECT else arg


def clause_entities(proposals: Iterable[Rule], goal: Iterable[Fact], state: State) -> set[str]:
    """What a search must think about for a proposed step whose until predicate is a goal
    fact (one step of regression, as for an action model): the things its proposal names
    besides those the goal binds (the cooler and its button, for a press until the mug
    contains water), as they are in ``state``."""
    out: set[str] = set()
    goals = tuple(goal)
    for rule in proposals:
        predicate = until_fact(rule.op) if rule.op is not None else None
        if predicate is None:
            continue
        for g in goals:
            if g.name != predicate.name or len(g.args) != len(predicate.args):
                continue
            bound = {a for a in predicate.args if is_var(a)}
            rest = tuple(p for p in rule.condition.positive
                         if not is_context(p.name) and not bound & set(p.args))
            for found in islice(match_all(rest, state), _MATCHES):
                out.update(v for k, v in found.items() if k not in bound)
    return out
