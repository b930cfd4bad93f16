"""Conditions of edges and steps as facts (ch. 9.4.1): each fact must hold, a fact named
``not <name>`` must not. Negated facts that share a variable are one negated conjunction: "an
extinguisher is not present" is that no extinguisher is in the room the robot is in,
``not (in(?any, ?here) and current(?here) and extinguisher(?any))``, not that some
extinguisher is elsewhere."""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.memory.facts import Fact, is_var
from rosie_cli.tasks.tcn import NEGATED

#: The room the robot is in, in a condition about what is present there.
HERE = "?here"

Split = tuple[tuple[Fact, ...], tuple[tuple[Fact, ...], ...]]


def split(condition: Iterable[Fact]) -> Split:
    """The facts that must hold, and the conjunctions that must not (the ``not`` dropped)."""
    held: list[Fact] = []
    groups: list[list[Fact]] = []
    for f in condition:
        if not f.name.startswith(NEGATED):
            held.append(f)
            continue
        fact = Fact(f.name[len(NEGATED):], f.args)
        shared = {a for a in f.args if is_var(a)}
        group = next((g for g in groups if shared & {a for x in g for a in x.args}), None)
        if group is None:
            groups.append([fact])
        else:
            group.append(fact)
    return tuple(held), tuple(tuple(g) for g in groups)


def strings(condition: Iterable[Fact]) -> list[str]:
    """A condition as an edge keeps it: ``utensil($1)``, ``not in(?any,?here) and ...``."""
    held, negated = split(condition)
    return [str(f) for f in held] + ["not " + " and ".join(str(f) for f in g) for g in negated]
