"""Superlative requests (ch. 5.4.1): "Find the heaviest block.", "Put the coldest block on the
goal."

Which block is the heaviest is known only once every block has been weighed, and a weight only
shows while the block rests on the scale (the temperature: on the thermometer). So the task is
a procedure over the belief world: it first looks into every bin (where only one is in view at a
time, that shows what is in each); then, while some candidate it believes in has no measure, put one
on the measuring region (clearing the region, and the blocks above the one wanted, into the
bins first; on an occupied bin a block goes on the top block of its pile, so that the agent
knows where it put it); once all are measured, put
the extreme one on the destination (the goal region when none is said), and say which one it
is (describe: what it is, where, and its measure). Each step is an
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
#: how long it keeps looking into a bin
LOOK_TIME = "1 second"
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
        facts = sorted(self.state.named_first(ON, handle))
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
        return len(self.pile(place))

    def by_depth(self, handles: list[str]) -> list[str]:
        """The handles, those with the fewest blocks above them first."""
        return sorted(handles, key=lambda h: (self.stack_size(h), h))

    def next_unmeasured(self, held: str | None = None) -> str | None:
        """The block to measure next (the least buried), other than the one held."""
        return next(iter(self.by_depth([h for h in self.unmeasured() if h != held])), None)


def _value(op: Op, role: str) -> str | None:
    arg = op.arg(role)
    return arg.value if arg is not None else None


def _pick(handle: str) -> Op:
    return Op("!pick-up", (Arg("arg1", handle),))


def _put(handle: str, place: str) -> Op:
    return Op("!put-down", (Arg("arg1", handle), Arg("arg2", place, ON)))


def _bins(table: _Table, held: str) -> list[str]:
    """Where a block not wanted now may go, best first: not on the pile the next block to
    measure is in (it would be buried again), then on the pile that buries the fewest blocks
    still wanted (to measure, or the one to bring), then the lowest."""
    wanted = (set(table.unmeasured()) | ({table.extreme()} - {None})) - {held}
    target = table.next_unmeasured(held)

    def key(place: str) -> tuple[bool, int, int, str]:
        pile = table.pile(place)
        return (target in pile, len(wanted & set(pile)), len(pile), place)

    return sorted(table.bins, key=key)


def _told(best: str, view: ProcedureView) -> Op | Step:
    """Found (and brought): it says which one it is, and then it is done."""
    describe = Op("!describe", (Arg("arg1", best),))
    done = describe in view.executed or describe in view.failed
    return Step.FINISHED if done else describe


def _first(ops: list[Op], failed: frozenset[Op]) -> Op | Step:
    """The first that has not failed (too often) yet; failed if all have."""
    return next((op for op in ops if op not in failed), Step.FAILED)


def _holding(table: _Table, held: str, failed: frozenset[Op]) -> Op | Step:
    best = table.extreme()
    places: list[str] = []
    if table.value(held) is None and table.region is not None:
        places.append(table.region)
    elif best == held and table.destination is not None:
        places.append(table.destination)
    places = [p for p in places if table.above(p) is None]  # occupied: a bin first
    places += [table.top_of(b) for b in _bins(table, held)]
    return _first([_put(held, p) for p in places if p != held], failed)


def _look(handle: str) -> Op:
    return Op("!face", (Arg("arg1", handle),))


def _looking(table: _Table, view: ProcedureView) -> Op | None:
    """Look into every bin before deciding: face it, and keep looking for a moment (long
    enough that what is there is believed, not taken for a passing false percept)."""
    executed = view.executed
    if executed and executed[-1].task == "!face":
        return Op("!wait", (Arg("arg1", LOOK_TIME),))
    looked = {op.args[0].value for op in executed if op.task == "!face" and op.args}
    unseen = [b for b in table.bins if b not in looked and _look(b) not in view.failed]
    return _look(unseen[0]) if unseen else None


def superlative_step(view: ProcedureView) -> Op | Step | None:
    table = _Table(view)
    look = _looking(table, view)
    if look is not None:
        return look
    if not table.candidates:
        return Step.FAILED
    held = table.held()
    if held is not None:
        return _holding(table, held, view.failed)
    return _next_pick(table, view.failed)


def _next_pick(table: _Table, failed: frozenset[Op]) -> Op | Step:
    best = table.extreme()
    if best is not None:
        if table.destination is None or table.on(best) == table.destination:
            return _told(best, table.view)
        on_goal = table.above(table.destination)
        wanted = [on_goal] if on_goal is not None else [best]
    else:
        on_region = table.above(table.region) if table.region is not None else None
        if on_region is not None and table.value(on_region) is not None:
            wanted = [on_region]  # measured: off the region, for the next one
        else:
            wanted = table.by_depth(table.unmeasured())
    return _first([_pick(table.top_of(h)) for h in wanted], failed)


FIND_SUPERLATIVE = InnateTask(
    WORD, Family.PERCEPTION,
    (Variant(Op(f"{WORD}1", (Arg("arg1", "?c"), Arg("property", "?p"), Arg("extreme", "?x"))),
             ()),
     Variant(Op(f"{WORD}1", (Arg("arg1", "?c"), Arg("property", "?p"), Arg("extreme", "?x"),
                             Arg("arg2", "?d", ON))), ())),
    (GoalSpec(procedural=True),),
    modelled=False, procedure=superlative_step,
)

def relocate_op(thing: str, place: str) -> Op:
    """Put this thing on that place (the anchoring experiment's random moves: its
    instructor points at both, ch. 5.4.1)."""
    return Op(f"{RELOCATE}1", (Arg("arg1", thing), Arg("arg2", place, ON)))


def relocate_step(view: ProcedureView) -> Op | Step | None:
    thing, place = _value(view.op, "arg1"), _value(view.op, "arg2")
    if thing is None or place is None:
        return Step.FAILED
    done = [op.task for op in view.executed]
    if "!put-down" in done:
        return Step.FINISHED
    grabbed = bool(view.state.named_first(S.GRABBED.value, thing))
    step = _put(thing, place) if grabbed else _pick(thing)
    return Step.FAILED if step in view.failed or (not grabbed and "!pick-up" in done) \
        else step


RELOCATE = "relocate"
RELOCATE_TASK = InnateTask(
    RELOCATE, Family.MANIPULATION,
    (Variant(Op(f"{RELOCATE}1", (Arg("arg1", "?o"), Arg("arg2", "?d", ON))), ()),),
    (GoalSpec(procedural=True),),
    modelled=False, procedure=relocate_step,
)

TASKS = (FIND_SUPERLATIVE, RELOCATE_TASK)
