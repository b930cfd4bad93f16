"""Superlative requests (ch. 5.4.1): "Find the heaviest block.", "Put the coldest block on the
goal."

Which block is the heaviest is known only once every block has been weighed, and a weight only
shows while the block rests on the scale (the temperature: on the thermometer). So the task is
a procedure over the belief world: while some candidate it believes in has no measure, put one
on the measuring region (clearing the region, and the blocks above the one wanted, into the
bins first; on an occupied bin a block goes on top of the stack); once all are measured, put
the extreme one on the destination (the goal region when none is said). Each step is an
arm command (pick-up, put-down), done through the execution cycle like any other primitive;
what perception shows afterwards is what the next step is chosen from. Its
success rests on the belief world: every anchor lost loses a measure, and the block must be
measured again (how the anchoring experiment of ch. 5.4 scores an agent).
"""

from __future__ import annotations

from rosie_cli.memory.facts import State
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import SpatialRelation
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.hooks import ProcedureView, Step

#: the region that measures each property (the agent's innate knowledge of the table)
MEASURED_ON = {"weight": "scale", "temperature": "thermometer"}
GOAL_REGION = "goal"
BIN = "bin"
WORD = "find-superlative"
ON = SpatialRelation.ON.value


def superlative_op(category: str, prop: str, extreme: str, destination: str | None) -> Op:
    """The task of finding the thing of that category with the highest (``max``) or lowest
    (``min``) value of the property, and putting it on the destination."""
    args = [Arg("arg1", category), Arg("property", prop), Arg("extreme", extreme)]
    if destination is not None:
        args.append(Arg("arg2", destination, ON))
    return Op(f"{WORD}1", tuple(args))


class _Table:
    """What the procedure reads off the belief state."""

    def __init__(self, view: ProcedureView) -> None:
        op = view.op
        self.view = view
        self.state: State = view.state
        self.category = _value(op, "arg1") or "block"
        self.prop = _value(op, "property") or "weight"
        self.highest = _value(op, "extreme") != "min"
        self.candidates = sorted(h for h in self._with(self.category)
                                 if view.box(h) is not None or self._held(h))
        region = self._with(MEASURED_ON.get(self.prop, "scale"))
        self.region = region[0] if region else None
        destination = op.arg("arg2")
        goals = self._with(GOAL_REGION)
        self.destination = destination.value if destination is not None else \
            (goals[0] if goals else None)
        self.bins = self._with(BIN)

    def _with(self, word: str) -> list[str]:
        return sorted(f.args[0] for f in self.state.named(word) if len(f.args) == 1)

    def _held(self, handle: str) -> bool:
        return bool(self.state.named_first(S.GRABBED.value, handle))

    def held(self) -> str | None:
        return next((h for h in self.candidates if self._held(h)), None)

    def value(self, handle: str) -> float | None:
        for f in self.state.named_first(self.prop, handle):
            try:
                return float(f.args[1])
            except ValueError:
                return None
        return None

    def on(self, handle: str) -> str | None:
        facts = self.state.named_first(ON, handle)
        return facts[0].args[1] if facts else None

    def above(self, handle: str) -> str | None:
        """The candidate resting on this one, if any."""
        return next((h for h in self.candidates if self.on(h) == handle), None)

    def top_of(self, handle: str) -> str:
        seen = {handle}
        while (up := self.above(handle)) is not None and up not in seen:
            seen.add(up)
            handle = up
        return handle

    def extreme(self) -> str | None:
        """The candidate with the highest (lowest) value, once every one is measured."""
        values = {h: self.value(h) for h in self.candidates}
        if not values or any(v is None for v in values.values()):
            return None
        sign = -1.0 if self.highest else 1.0
        return min(values, key=lambda h: (sign * (values[h] or 0.0), h))

    def unmeasured(self) -> list[str]:
        return [h for h in self.candidates if self.value(h) is None]

    def pile(self, place: str) -> list[str]:
        """The candidates resting on the place, bottom first."""
        out: list[str] = []
        handle = place
        while (up := self.above(handle)) is not None and up not in out:
            out.append(up)
            handle = up
        return out

    def stack_size(self, place: str) -> int:
        count, handle = 0, place
        while (up := self.above(handle)) is not None and count < len(self.candidates):
            count, handle = count + 1, up
        return count


def _value(op: Op, role: str) -> str | None:
    arg = op.arg(role)
    return arg.value if arg is not None else None


def _pick(handle: str) -> Op:
    return Op("!pick-up", (Arg("arg1", handle),))


def _put(handle: str, place: str) -> Op:
    return Op("!put-down", (Arg("arg1", handle), Arg("arg2", place, ON)))


def _bin_for(table: _Table, held: str) -> str | None:
    """Where a block not wanted now goes: the top of the least full bin (itself if empty),
    not burying a block still to be measured or the one wanted, where it can."""
    if not table.bins:
        return None
    wanted = set(table.unmeasured()) | {table.extreme()} - {None}

    def buries(place: str) -> bool:
        return bool(wanted & set(table.pile(place)))

    least = min(table.bins, key=lambda b: (buries(b), table.stack_size(b), b))
    return table.top_of(least)


def _clear(table: _Table, place: str | None) -> Op | None:
    """Take off what rests on the place (the top of the pile first)."""
    if place is None:
        return None
    up = table.above(place)
    return _pick(table.top_of(up)) if up is not None else None


def _holding(table: _Table, held: str) -> Op | Step:
    best = table.extreme()
    if table.value(held) is None and table.region is not None:
        return _clear_or(table, table.region, _put(held, table.region), held)
    if best == held and table.destination is not None:
        return _clear_or(table, table.destination, _put(held, table.destination), held)
    place = _bin_for(table, held)
    return _put(held, place) if place is not None else Step.FAILED


def _clear_or(table: _Table, place: str, then: Op, held: str) -> Op | Step:
    """Put the held block there, unless something is there: then put it in a bin first."""
    if table.above(place) is None:
        return then
    bin_top = _bin_for(table, held)
    return _put(held, bin_top) if bin_top is not None else Step.FAILED


def superlative_step(view: ProcedureView) -> Op | Step | None:
    table = _Table(view)
    if not table.candidates:
        return Step.FAILED
    held = table.held()
    step: Op | Step | None
    if held is not None:
        step = _holding(table, held)
    else:
        step = _next_pick(table)
    if isinstance(step, Op) and step in view.failed:
        return Step.FAILED
    return step


def _next_pick(table: _Table) -> Op | Step:
    best = table.extreme()
    if best is not None:
        if table.destination is None or table.on(best) == table.destination:
            return Step.FINISHED
        return _clear(table, table.destination) or _pick(table.top_of(best))
    on_region = table.above(table.region) if table.region is not None else None
    if on_region is not None and table.value(on_region) is not None:
        return _pick(table.top_of(on_region))  # measured: off the region, for the next one
    wanted = min(table.unmeasured(), key=lambda h: (table.stack_size(h), h))
    return _pick(table.top_of(wanted))


FIND_SUPERLATIVE = InnateTask(
    WORD, Family.PERCEPTION,
    (Variant(Op(f"{WORD}1", (Arg("arg1", "?c"), Arg("property", "?p"), Arg("extreme", "?x"))),
             ()),
     Variant(Op(f"{WORD}1", (Arg("arg1", "?c"), Arg("property", "?p"), Arg("extreme", "?x"),
                             Arg("arg2", "?d", ON))), ())),
    (GoalSpec(procedural=True),),
    modelled=False, procedure=superlative_step,
)

TASKS = (FIND_SUPERLATIVE,)
