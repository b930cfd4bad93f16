"""Branches of the goal graph (ch. 9.4.3, Fig. 9.2-9.5; beyond it, 9.7).

A conditional goal or step given at a decision point is a new node whose incoming ``next``
edge carries the conditions. By default the branch is temporary: the new node leads to a *join*
node (a goal node with nothing to achieve, marked ``join_of`` its decision point), and the
decision point leads there too, with no condition, as the else branch (Fig. 9.3, left). With
"first" the split is permanent (no join); with "only" the node leads to the terminal. An edge
with conditions is preferred over one without when both fit (tasks/execution/goals.py).

Beyond the dissertation: "Otherwise, ..." fills the else branch of the last conditional (it
replaces the decision point's edge to the join), and "Otherwise, if ..., then ..." adds another
conditional branch to the same join, an else-if chain.

Blocks (beyond the dissertation, 9.7, Fig. 9.12: a branch of several steps, and several
branches, that rejoin): "If C, then do the following tasks." opens a :class:`Block` at the
decision point G; its steps chain from G, the first on the edge with C; "Otherwise." (or
"Otherwise, if C2, then do the following tasks.") begins another branch from G; "End of if."
makes a join node J that the last node of each branch leads to (and G itself, unconditioned,
when there was no else branch). While a block is taught, where the next step goes (the last
node of the branch being taught) is kept apart from where the task is: a branch whose
condition does not hold now is learned, not done.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.procedural import RuleKind, RuleStore
from rosie_cli.tasks.tcn import JOIN_OF, TERMINAL, TaskConceptNetwork


def join(tcn: TaskConceptNetwork, decision: str, branch: str) -> str:
    """Merge ``branch`` back: it and ``decision`` (unconditioned, the else branch) lead to a
    join node, which is returned; a branch added to a decision point that has one already
    (an else-if) joins that one."""
    node = join_at(tcn, decision)
    if node is None:
        node = tcn.add_goal(decision)
        tcn.set_join(node, decision)
    tcn.add_next(branch, node)
    return node


def join_at(tcn: TaskConceptNetwork, decision: str) -> str | None:
    """The join node of the branches leaving ``decision``, if they merge."""
    return next((target for target, _ in tcn.successors(decision)
                 if target in tcn.graph and tcn.graph.nodes[target].get(JOIN_OF) == decision),
                None)


def decision_of(tcn: TaskConceptNetwork, node: str) -> str | None:
    """The decision point whose branches merge at ``node`` (None: not a join node)."""
    if node not in tcn.graph:
        return None
    decision = tcn.graph.nodes[node].get(JOIN_OF)
    return str(decision) if decision is not None else None


def default_edge(tcn: TaskConceptNetwork, decision: str) -> str | None:
    """Where ``decision`` leads when no condition holds (its edge without one)."""
    return next((target for target, condition in tcn.successors(decision) if not condition),
                None)


def otherwise(tcn: TaskConceptNetwork, rules: RuleStore, decision: str, node: str,
              merge: bool = True) -> None:
    """Make ``node`` (a goal just added after ``decision``, or the terminal) the else branch of
    ``decision``: the edge that went straight to the join goes through it now (``merge``; a
    goal that is the only one ends the task instead), and the rule that chose the old edge is
    forgotten."""
    target = join_at(tcn, decision)
    if target is not None:
        tcn.remove_next(decision, target)
        forget_edge(tcn, rules, decision, target)
        if merge and node != TERMINAL:
            tcn.add_next(node, target)
    if node == TERMINAL:
        tcn.add_next(decision, TERMINAL)


def forget_edge(tcn: TaskConceptNetwork, rules: RuleStore, source: str, target: str) -> None:
    handle = tcn.goal_handle(target)
    for rule in list(rules.get(RuleKind.SELECT_NEXT_GOAL, tcn.handle, tcn.goal_handle(source))):
        if rule.next_goal == handle:
            rules.remove(rule.name)


@dataclass
class Block:
    """A block being taught (a task instance's ``blocks``, innermost last)."""

    #: the decision point its branches leave from
    decision: str
    #: the condition of the branch being taught (over entities; none: the else branch)
    when: tuple[Fact, ...] = ()
    #: the descriptions of the entities of ``when`` (implicit slots keep them)
    words: dict[str, tuple[str, ...]] = field(default_factory=dict)
    #: the last node of the branch being taught (None: it has no step yet)
    last: str | None = None
    #: the task is on the branch being taught: its steps are done as they are taught (and
    #: the next one goes after the task's current goal)
    follows: bool = False
    #: the last nodes of the branches taught before it
    ends: list[str] = field(default_factory=list)
    #: the branch being taught is the else branch
    otherwise: bool = False
    #: how many loops were being taught when the block began (one begun in it ends in it)
    loops: int = 0


def position(block: Block, goal: str) -> str | None:
    """Where the next step of ``block`` goes: after the task's current goal ``goal`` when the
    task is on the branch, else after the branch's last node (None: the branch has no step
    yet, so the step's edge leaves the decision point with the branch's condition)."""
    if block.last is None:
        return None
    return goal if block.follows else block.last


def close(tcn: TaskConceptNetwork, block: Block, last: str) -> str:
    """"End of if.": the last node of each branch (``last``: of the one being taught) leads to
    a new join node, which is returned; the decision point too, with no condition, when the
    block had no else branch."""
    ends = [e for e in (*block.ends, last) if e != TERMINAL]
    node = tcn.add_goal(ends[0])
    tcn.set_join(node, block.decision)
    for end in ends[1:]:
        tcn.add_next(end, node)
    if not block.otherwise:
        tcn.add_next(block.decision, node)
    return node


def after_branch(tcn: TaskConceptNetwork, decision: str, before: set[str]) -> str:
    """Where the next step goes after a conditional step taught at ``decision`` (its targets
    were ``before``): the join node, if the branch rejoins; the new node of a permanent split;
    else (the branch ends the task) the decision point."""
    joined = join_at(tcn, decision)
    if joined is not None:
        return joined
    new = [t for t, _ in tcn.successors(decision) if t not in before]
    if not new or new[0] == TERMINAL or TERMINAL in {t for t, _ in tcn.successors(new[0])}:
        return decision
    return new[0]
