"""A compiled join (``compiled.Join``) as Python code: one nested loop per pattern, its tests
inline, the constants in closure variables. The search runs a join in every state it
expands; as code, a match costs no call per pattern and no loop over argument places.

The code is made from the join's shape only (its steps, slots and tests, the constants as
``k0``, ``k1``...), so the joins of every op of a task share one compiled function, made the
first time a join of that shape runs; each join binds its own constants to it. No constant
is written into the code: names and arguments are values of the closure.
"""

from __future__ import annotations

from collections.abc import Callable
from enum import Enum
from typing import TYPE_CHECKING, Any

from rosie_cli.memory.facts import Fact

if TYPE_CHECKING:
    from rosie_cli.tasks.planner.compiled import Join, Template, Term, Tests


class Mode(Enum):
    """What a join's code does with its matches."""

    #: whether there is one (``holds(state) -> bool``)
    HOLDS = "holds"
    #: the facts each match adds and deletes (``apply(state, adds, deletes) -> None``)
    APPLY = "apply"


#: made functions by their code: ``make(K)`` returns the join's function with constants K
_MADE: dict[str, Callable[[tuple[Any, ...]], Callable[..., Any]]] = {}
_SIGNATURE = {Mode.HOLDS: "state", Mode.APPLY: "state, adds, deletes"}
#: what the code returns when no match is left (or a test before any loop fails)
_NONE = {Mode.HOLDS: "return False", Mode.APPLY: "return"}


class _Writer:
    """The code of one join, and its constants."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.constants: list[object] = []

    def constant(self, value: object) -> str:
        self.constants.append(value)
        return f"k{len(self.constants) - 1}"

    def term(self, term: Term) -> str:
        return f"v{term}" if term.__class__ is int else self.constant(term)

    def fact(self, made: Template) -> str:
        args = ", ".join(self.term(t) for t in made.terms)
        return f"F(Fact, ({self.constant(made.name)}, ({args}{',' if made.terms else ''})))"

    def line(self, depth: int, text: str) -> None:
        self.lines.append("    " * depth + text)

    def tests(self, depth: int, tests: Tests | None, failed: str) -> None:
        """A join's tests at one level (absence tests, distinct pairs), each ``failed``."""
        if tests is None:
            return
        absent, distinct = tests
        for conj in absent:
            self.line(depth, f"if {' and '.join(f'{self.fact(t)} in facts' for t in conj)}:")
            self.line(depth + 1, failed)
        for a, b in distinct:
            self.line(depth, f"if {self.term(a)} == {self.term(b)}:")
            self.line(depth + 1, failed)


def generated(join: Join, mode: Mode,
              made: tuple[tuple[Template, ...], tuple[Template, ...]] = ((), ())
              ) -> Callable[..., Any]:
    """The join's function of ``mode`` (for ``Mode.APPLY``, adding the facts ``made[0]``
    and deleting ``made[1]`` of each match)."""
    w = _Writer()
    levels = join.levels
    w.tests(2, levels[0], _NONE[mode])
    depth = 2
    for i, step in enumerate(join.steps):
        source = f"named({w.constant(step.name)})" if step.first is None else \
            f"first({w.constant(step.name)}, {w.term(step.first)})"
        w.line(depth, f"for f in {source}:")
        depth += 1
        w.line(depth, "a = f.args")
        w.line(depth, f"if len(a) != {int(step.arity)}:")
        w.line(depth + 1, "continue")
        for place, slot in step.binds:
            w.line(depth, f"v{int(slot)} = a[{int(place)}]")
        for place, term in step.equal:
            w.line(depth, f"if a[{int(place)}] != {w.term(term)}:")
            w.line(depth + 1, "continue")
        w.tests(depth, levels[i + 1], "continue")
    _innermost(w, depth, mode, made)
    w.line(2, _NONE[mode])
    return _made(w, mode)


def _innermost(w: _Writer, depth: int, mode: Mode,
               made: tuple[tuple[Template, ...], tuple[Template, ...]]) -> None:
    if mode is Mode.HOLDS:
        w.line(depth, "return True")
        return
    add, delete = made
    for t in add:
        w.line(depth, f"adds.add({w.fact(t)})")
    for t in delete:
        w.line(depth, f"deletes.add({w.fact(t)})")
    if not add and not delete:
        w.line(depth, "pass")


def _made(w: _Writer, mode: Mode) -> Callable[..., Any]:
    names = [f"k{n}" for n in range(len(w.constants))]
    head = ["def make(K):"]
    if names:
        head.append(f"    {', '.join(names)}, = K")
    head.append(f"    def run({_SIGNATURE[mode]}):")
    body = "\n".join(w.lines)
    for local, source in (("named", "state.named"), ("first", "state.named_first"),
                          ("facts", "state.facts")):
        if f"{local}(" in body or f" in {local}:" in body:  # only what the code reads
            head.append(f"        {local} = {source}")
    code = "\n".join([*head, body, "    return run", ""])
    make = _MADE.get(code)
    if make is None:
        space: dict[str, Any] = {"F": tuple.__new__, "Fact": Fact}
        exec(compile(code, "<rosie_cli join>", "exec"), space)  # noqa: S102 (no constant in it)
        make = _MADE[code] = space["make"]
    return make(tuple(w.constants))


__all__ = ["Mode", "generated"]
