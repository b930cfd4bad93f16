"""Compiled joins (``compiled.Join``) and an op's ground models as Python code: one nested
loop per pattern, its tests inline, the constants in closure variables. The search runs them
in every state it expands; as code, a match costs no call per pattern and no loop over
argument places, and what an op's step changes is one call (:func:`changer`).

The code is made from the shape only (steps, slots and tests, which tests a model makes, the
constants as ``k0``, ``k1``...), so the joins and models of every op of a task share one
compiled function, made the first time that shape is ground; each binds its own constants
to it. No constant is written into the code: names and arguments are values of the closure.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from enum import Enum
from typing import TYPE_CHECKING, Any

from rosie_cli.memory.facts import Fact

if TYPE_CHECKING:
    from rosie_cli.tasks.planner.compiled import Join, Template, Term, Tests
    from rosie_cli.tasks.planner.grounded import Conditional, GroundCondition, GroundModel


class Mode(Enum):
    """What a join's code does with its matches."""

    #: whether there is one (``holds(state) -> bool``)
    HOLDS = "holds"
    #: the facts each match adds and deletes (``apply(state, adds, deletes) -> None``)
    APPLY = "apply"


#: made functions by their code: ``make(K)`` returns the function with constants K
_MADE: dict[str, Callable[[tuple[Any, ...]], Callable[..., Any]]] = {}
_SIGNATURE = {Mode.HOLDS: "state", Mode.APPLY: "state, adds, deletes"}
#: what the code returns when no match is left (or a test before any loop fails)
_NONE = {Mode.HOLDS: "return False", Mode.APPLY: "return"}
#: what the code reads of the state, read once
_LOCALS = (("named", "state.named", re.compile(r"\bnamed\(")),
           ("first", "state.named_first", re.compile(r"\bfirst\(")),
           ("facts", "state.facts", re.compile(r"\bfacts\b")))


class _Writer:
    """The code of one function, and its constants."""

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

    def failing(self, tests: Tests) -> list[str]:
        """Each test at one level as an expression true when it fails."""
        absent, distinct = tests
        return [*(" and ".join(f"{self.fact(t)} in facts" for t in conj) for conj in absent),
                *(f"{self.term(a)} == {self.term(b)}" for a, b in distinct)]

    def loops(self, depth: int, join: Join, early: str | None) -> int:
        """The join's loops from ``depth``; the depth of their innermost body. Tests before
        any loop that fail ``early`` (a statement), or (None) guard the loops."""
        first = join.levels[0]
        if first is not None:
            failing = self.failing(first)
            if early is None:
                self.line(depth, f"if not ({') and not ('.join(failing)}):")
                depth += 1
            else:
                for test in failing:
                    self.line(depth, f"if {test}:")
                    self.line(depth + 1, early)
        for i, step in enumerate(join.steps):
            source = f"named({self.constant(step.name)})" if step.first is None else \
                f"first({self.constant(step.name)}, {self.term(step.first)})"
            self.line(depth, f"for f in {source}:")
            depth += 1
            self.line(depth, "a = f.args")
            self.line(depth, f"if len(a) != {int(step.arity)}:")
            self.line(depth + 1, "continue")
            for place, slot in step.binds:
                self.line(depth, f"v{int(slot)} = a[{int(place)}]")
            for place, term in step.equal:
                self.line(depth, f"if a[{int(place)}] != {self.term(term)}:")
                self.line(depth + 1, "continue")
            tests = join.levels[i + 1]
            for test in self.failing(tests) if tests is not None else ():
                self.line(depth, f"if {test}:")
                self.line(depth + 1, "continue")
        return depth

    def made(self, depth: int, made: tuple[tuple[Template, ...], tuple[Template, ...]]) -> None:
        """The facts a match adds and deletes."""
        add, delete = made
        for t in add:
            self.line(depth, f"adds.add({self.fact(t)})")
        for t in delete:
            self.line(depth, f"deletes.add({self.fact(t)})")
        if not add and not delete:
            self.line(depth, "pass")

    def applies(self, condition: GroundCondition) -> str:
        """An expression true where ``condition`` applies."""
        clauses = [f"{self.constant(condition.needs)} <= facts"] if condition.needs else []
        clauses += [f"not {self.constant(g)} <= facts" for g in condition.ground_absent]
        clauses += [f"not {self.constant(e.holds)}(state)" for e in condition.open_absent]
        return " and ".join(clauses) or "True"

    def function(self, signature: str) -> Callable[..., Any]:
        names = [f"k{n}" for n in range(len(self.constants))]
        head = ["def make(K):"]
        if names:
            head.append(f"    {', '.join(names)}, = K")
        head.append(f"    def run({signature}):")
        body = "\n".join(self.lines)
        head += [f"        {local} = {source}" for local, source, used in _LOCALS
                 if used.search(body)]  # only what the code reads
        code = "\n".join([*head, body, "    return run", ""])
        make = _MADE.get(code)
        if make is None:
            space: dict[str, Any] = {"F": tuple.__new__, "Fact": Fact}
            exec(compile(code, "<rosie_cli join>", "exec"), space)  # noqa: S102 (no constant)
            make = _MADE[code] = space["make"]
        return make(tuple(self.constants))


def generated(join: Join, mode: Mode,
              made: tuple[tuple[Template, ...], tuple[Template, ...]] = ((), ())
              ) -> Callable[..., Any]:
    """The join's function of ``mode`` (for ``Mode.APPLY``, adding the facts ``made[0]``
    and deleting ``made[1]`` of each match)."""
    w = _Writer()
    depth = w.loops(2, join, _NONE[mode])
    if mode is Mode.HOLDS:
        w.line(depth, "return True")
    else:
        w.made(depth, made)
    w.line(2, _NONE[mode])
    return w.function(_SIGNATURE[mode])


def changer(models: Sequence[GroundModel]) -> Callable[[Any], Any]:
    """``change(state)``: what the first of ``models`` that applies in a state changes
    there, None if none applies. A model's change is as ``schema.changes`` says: its fixed
    change, with every ground fact an instance of a conditional effect adds, and every fact
    one deletes unless some instance adds it."""
    w = _Writer()
    for model in models:
        w.line(2, f"if {w.applies(model.condition)}:")
        fixed = w.constant(model.fixed)
        if not model.dynamic:
            w.line(3, f"return {fixed}")
            continue
        w.line(3, "adds = set()")
        w.line(3, "deletes = set()")
        for effect in model.dynamic:
            _effect(w, effect)
        w.line(3, "if not adds and not deletes:")
        w.line(4, f"return {fixed}")
        w.line(3, f"added = {w.constant(model.fixed[0])} | adds")
        w.line(3, f"return added, ({w.constant(model.fixed[1])} | deletes) - added")
    w.line(2, "return None")
    return w.function("state")


def _effect(w: _Writer, effect: Conditional) -> None:
    """A conditional effect, putting what it adds and deletes in ``adds`` and ``deletes``."""
    if effect.unless is not None:
        w.line(3, f"if {w.applies(effect.unless)}:")
        w.line(4, f"adds.update({w.constant(effect.ground_add)})")
        w.line(4, f"deletes.update({w.constant(effect.delete)})")
    elif effect.joined is not None:
        w.made(w.loops(3, effect.joined, None), effect.made)
    else:  # matched
        w.line(3, f"{w.constant(effect.apply)}(state, adds, deletes)")


__all__ = ["Mode", "changer", "generated"]
