"""Opportunistic tasks (ch. 9.4.4): "Whenever you see a fire, then raise a fire-alarm." A rule
(kind opportunistic) that the executor tries at every decision point of any task, and when the
world changes while the agent is idle: when its conditions hold it interrupts the current task
with its own, then the current task resumes. It is learned from the sentence directly: what the
conditions describe becomes variables (what an indefinite "a fire", and "it" or the same words
in the command, refer to); anything else the command is about is kept as its description (the
rule's ``desired`` facts over ``?d`` variables: "a fire-alarm", "the CO"), found or made when
the rule fires, so that a knowledge file holds no entity of the session that taught it. The
dissertation instead imagines the situation and chunks the proposal, which gives the same
rule."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import Opportunistic
from rosie_cli.interaction import templates
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.interaction.reference import Referent
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks.execution.opportunism import OPPORTUNITY_THING
from rosie_cli.tasks.innate.communication import description_fact

PRONOUNS = frozenset({"it", "them"})
THING = OPPORTUNITY_THING
Commit = Callable[[], None]


def standing(agent: Pupil, g: Grounder, message: Opportunistic) -> Commit:
    """A standing instruction, taken at any time: learned at once, tried at every decision."""
    bound = Bound()
    facts, op, variables = opportunity_rule(g, message, bound)
    if op.task not in agent.tcns:
        verb = message.command.verb
        raise DialogueError(f"I don't know how to {verb} yet: teach me first, then tell "
                            f"me when to do it.", text=message.text,
                            examples=(f"{verb.capitalize()} the fork.",))

    def learn() -> None:
        g.create(bound)
        agent.runtime.learn(variablized(facts, op, variables, bound))
        agent.events.emit(AgentSaid(templates.NOTED))
    return learn


def opportunity_rule(g: Grounder, message: Opportunistic, bound: Bound) -> tuple[
        list[Fact], Op, dict[int, str]]:
    """The condition facts and the command over ``bound``'s placeholders (``#i``), and which
    placeholders become variables."""
    facts = [f for c in message.conditions for f in g.condition(c, bound)]
    described = len(bound.referents)
    if not described:
        raise DialogueError("Whenever what happens? Name something I can see.",
                            text=message.text,
                            examples=("Whenever you see a fire, then raise the alarm.",))
    command = message.command
    if command.object is not None and command.object.text.lower() in PRONOUNS:
        command = replace(command, object=message.conditions[0].subject)  # "pick it up"
    op = g.task_op(command, bound)
    variables = {i: f"?w{i + 1}" for i in range(described)}
    for i in range(described, len(bound.referents)):
        referent = bound.referents[i]
        same = next((j for j in range(described) if _same(bound.referents[j], referent)), None)
        if same is not None:
            variables[i] = variables[same]
    return facts, op, variables


def _same(a: Referent, b: Referent) -> bool:
    """The command's thing is the condition's: the same entity, or the same new words."""
    return a.handle == b.handle if a.handle is not None else b.handle is None and \
        a.words == b.words


def variablized(facts: list[Fact], op: Op, variables: dict[int, str], bound: Bound) -> Rule:
    """The rule, once the referents that stay entities are made (``bound.handles``)."""
    def term(value: str) -> str:
        if not value.startswith("#"):
            return value
        index = int(value[1:])
        return variables.get(index, f"{THING}{index + 1}")

    described = [description_fact(w, variables[i]) for i in sorted(set(variables))
                 if i < len(bound.referents) and variables[i] == f"?w{i + 1}"
                 for w in bound.referents[i].words]
    positive = (*described, *(Fact(f.name, tuple(term(a) for a in f.args)) for f in facts))
    template = Op(op.task, tuple(Arg(a.role, term(a.value), a.relation) for a in op.args))
    things = tuple(description_fact(w, f"{THING}{i + 1}") for i in sorted(bound.handles)
                   if i not in variables and f"#{i}" in {a.value for a in op.args}
                   for w in bound.referents[i].words)
    return Rule(RuleKind.OPPORTUNISTIC, f"opportunistic*{op.task}*1", Condition(positive),
                op=template, desired=things)

