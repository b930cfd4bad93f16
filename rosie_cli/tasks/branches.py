"""Branches of the goal graph (ch. 9.4.3, Fig. 9.2-9.5; beyond it, 9.7).

A conditional goal or step given at a decision point is a new node whose incoming ``next``
edge carries the conditions. By default the branch is temporary: the new node leads to a *join*
node (a goal node with nothing to achieve, marked ``join_of`` its decision point), and the
decision point leads there too, with no condition, as the else branch (Fig. 9.3, left). With
"first" the split is permanent (no join); with "only" the node leads to the terminal. An edge
with conditions is preferred over one without when both fit (tasks/goals.py).

Beyond the dissertation: "Otherwise, ..." fills the else branch of the last conditional (it
replaces the decision point's edge to the join), and "Otherwise, if ..., then ..." adds another
conditional branch to the same join, an else-if chain.
"""

from __future__ import annotations

from rosie_cli.memory.procedural import RuleKind, RuleStore
from rosie_cli.tasks.tcn import TERMINAL, TaskConceptNetwork

#: node attribute of a join node: the decision point whose branches merge there
JOIN_OF = "join_of"


def join(tcn: TaskConceptNetwork, decision: str, branch: str) -> str:
    """Merge ``branch`` back: it and ``decision`` (unconditioned, the else branch) lead to a
    join node, which is returned; a branch added to a decision point that has one already
    (an else-if) joins that one."""
    node = join_at(tcn, decision)
    if node is None:
        node = tcn.add_goal(decision)
        tcn.graph.nodes[node][JOIN_OF] = decision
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
        tcn.graph.remove_edge(decision, target)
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
