"""What an innate task is, and how it becomes the same TCN + rules a learned task has (ch. 7.2).

An innate task is declared as data: its argument variants (each with the proposal conditions
of the normal agent, the extra ones of the strict agent, and the stricter conditions of the
motor command that actually performs it), its goals, and its action model. From that we build
its Task Concept Network and its rules. Nothing downstream can tell innate from learned, except
that an innate task's rules also propose and prefer its *primitive*: the motor command, shown as
``!pick-up`` on the stack but never in the trace.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.tasks.innate.hooks import MotorMapping, Procedure, finished_fact
from rosie_cli.tasks.tcn import START, TERMINAL, GoalMode, SlotType, TaskConceptNetwork
from rosie_cli.world.types import MotorCommand

MOTOR_PREFIX = "!"
EXECUTED = "^executed"


class Family(StrEnum):
    MANIPULATION = "manipulation"
    MOVEMENT = "movement"
    PERCEPTION = "perception"
    COMMUNICATION = "communication"
    MENTAL = "mental"


class AgentVariant(StrEnum):
    """Innate knowledge of the agents compared in the experiments: the 'normal' and the
    'strict' agent's preconditions (ch. 7.5); the fill experiment's agents (ch. 8.4.2): agent 2
    is the normal agent, agent 1 (``button-model``) also has an action model of the water
    cooler's button, agent 3 (``no-subgoals``) learns no procedural subgoals where explanation
    fails."""

    NORMAL = "normal"
    STRICT = "strict"
    BUTTON_MODEL = "button-model"
    NO_SUBGOALS = "no-subgoals"
    #: the anchoring experiment's agents (ch. 5.4, Table 5.4): the normal agent's innate
    #: knowledge, with perception only (A1), + action knowledge (A2), + object permanence (A3),
    #: + segmentation reasoning (A4, what every other agent has)
    A1 = "A1"
    A2 = "A2"
    A3 = "A3"
    A4 = "A4"


@dataclass(frozen=True)
class Variant:
    """One argument pattern of a task with its proposal conditions."""

    op: Op
    normal: tuple[Fact, ...]
    strict_extra: tuple[Fact, ...] = ()
    motor: tuple[Fact, ...] = ()
    motor_negated: tuple[tuple[Fact, ...], ...] = ()
    normal_negated: tuple[tuple[Fact, ...], ...] = ()
    #: whether a proposal rule proposes it (say to the instructor is only ever instructed)
    proposed: bool = True


@dataclass(frozen=True)
class Strategy:
    """An innate subtask proposal inside the task, preferred with a priority (higher first):
    how find picks its search strategies (Table B.3), how go-to-location goes to a waypoint."""

    op: Op
    condition: Condition
    priority: int = 0


@dataclass(frozen=True)
class GoalSpec:
    """A goal node: predicates over the op's variables, selected when ``when`` holds of the
    task's arguments; ``executes_motor`` makes it the procedural goal of running the command."""

    predicates: tuple[Fact, ...] = ()
    when: Condition = field(default_factory=Condition)
    executes_motor: bool = False
    #: the goal is that the task's procedure says it has finished
    procedural: bool = False
    #: further conditions binding variables the predicates use (``waypoint(?l, ?w)``)
    binding: tuple[Fact, ...] = ()
    #: how the predicates are to hold: kept, for follow (ch. 8.1.2)
    mode: GoalMode = GoalMode.ACHIEVE


@dataclass(frozen=True)
class InnateTask:
    word: str
    family: Family
    variants: tuple[Variant, ...]
    goals: tuple[GoalSpec, ...]
    effects: tuple[Effect, ...] = ()
    motor: MotorCommand | None = None
    modelled: bool = True
    procedure: Procedure | None = None
    motor_mapping: MotorMapping | None = None
    strategies: tuple[Strategy, ...] = ()
    #: its primitive is an operation on the agent's own memories (remember, recall)
    mental: bool = False
    #: effects only some agents' action model has (the cooler's button: agent 1 of 8.4.2)
    variant_effects: tuple[tuple[AgentVariant, tuple[Effect, ...]], ...] = ()

    def effects_for(self, variant: AgentVariant) -> tuple[Effect, ...]:
        """The effects of its action model for that agent."""
        extra = tuple(e for v, effects in self.variant_effects if v is variant for e in effects)
        return self.effects + extra

    @property
    def handle(self) -> str:
        return f"{self.word}1"

    @property
    def primitive(self) -> str:
        return f"{MOTOR_PREFIX}{self.word}"


def executed_fact(op: Op) -> Fact:
    """The context fact that ``op`` has been executed in the current task instance."""
    flat: list[str] = [op.task]
    for a in op.args:
        flat += [a.role, a.relation, a.value]
    return Fact(EXECUTED, tuple(flat))


def primitive_op(task: InnateTask, op: Op) -> Op:
    return Op(task.primitive, op.args)


def build_tcn(task: InnateTask) -> TaskConceptNetwork:
    tcn = TaskConceptNetwork(task.handle, task.word, innate=True)
    widest = _model_ops(task)[-1]
    slot_of: dict[str, str] = {}
    by_role: dict[tuple[str, str], str] = {}
    for template in _model_ops(task):
        for arg in template.args:
            if arg.relation:
                key = (arg.role, "relation")
                by_role.setdefault(key, tcn.add_slot(SlotType.RELATION, arg.role).id)
                slot_of[arg.relation] = by_role[key]
            key = (arg.role, "value")
            by_role.setdefault(key, tcn.add_slot(SlotType.OBJECT, arg.role).id)
            slot_of[arg.value] = by_role[key]
    for spec in task.goals:
        preds = tuple(Fact(slot_of.get(p.name, p.name),
                           tuple(slot_of.get(a, a) for a in p.args)) for p in spec.predicates)
        goal = tcn.add_goal(START, preds, condition=_condition_data(spec.when), mode=spec.mode)
        if spec.executes_motor:
            template = Op(task.primitive, tuple(
                Arg(a.role, slot_of[a.value], slot_of.get(a.relation, a.relation))
                for a in widest.args))
            tcn.add_steps(goal, (tcn.add_subtask(goal, template),))
        tcn.add_next(goal, TERMINAL)
    return tcn


def build_rules(task: InnateTask, variant: AgentVariant) -> list[Rule]:
    rules: list[Rule] = []
    stem = task.handle
    primitives: set[tuple[Op, tuple[Fact, ...], tuple[tuple[Fact, ...], ...]]] = set()
    for number, v in enumerate(task.variants, start=1):
        if task.modelled and v.proposed:
            extra = v.strict_extra if variant is AgentVariant.STRICT else ()
            rules.append(Rule(RuleKind.TASK_PROPOSAL, f"innate*propose*{stem}*{number}",
                              Condition(v.normal + extra, v.normal_negated), op=v.op,
                              innate=True))
        motor_key = (v.op, v.motor, v.motor_negated)  # variants that differ only in proposal
        if (task.motor is not None or task.mental) and task.procedure is None \
                and motor_key not in primitives:
            primitives.add(motor_key)
            own_args = tuple(_arg_pattern(a) for a in v.op.args)
            given = {a.role for a in v.op.args}
            missing = tuple((_arg_pattern(a),) for a in _role_args(task) if a.role not in given)
            rules.append(Rule(
                RuleKind.SUBTASK_PROPOSAL, f"innate*propose*{task.primitive}*{number}",
                Condition(own_args + v.motor, v.motor_negated + missing), task=stem,
                op=primitive_op(task, v.op), innate=True))
    for template in _model_ops(task):
        arity = _pattern_name(task, template)
        effects = task.effects_for(variant)
        if task.modelled:
            rules.append(Rule(RuleKind.ACTION_MODEL, f"innate*model*{stem}*{arity}",
                              op=template, effects=effects, innate=True))
        if task.motor is not None and (task.modelled or _runs_motor(task)):
            # inside the task, planning can lead up to its command (find, then ask)
            rules.append(Rule(RuleKind.ACTION_MODEL, f"innate*model*{task.primitive}*{arity}",
                              op=primitive_op(task, template), effects=effects,
                              innate=True))
    rules += _goal_rules(task)
    if (task.motor is not None or task.mental) and task.procedure is None:
        rules += _motor_policies(task)
    rules += _strategy_rules(task)
    return rules


def _runs_motor(task: InnateTask) -> bool:
    return task.procedure is None and any(g.executes_motor for g in task.goals)


def _strategy_rules(task: InnateTask) -> list[Rule]:
    """A subtask proposal and a preference (with its priority) for each strategy."""
    out = []
    for number, strategy in enumerate(task.strategies, start=1):
        name = f"{task.handle}*{strategy.op.task}*{number}"
        out.append(Rule(RuleKind.SUBTASK_PROPOSAL, f"innate*propose*{name}",
                        strategy.condition, task=task.handle, op=strategy.op, innate=True))
        for goal in range(1, len(task.goals) + 1):
            out.append(Rule(RuleKind.POLICY, f"innate*prefer*{name}*{goal}", strategy.condition,
                            task=task.handle, goal=f"{task.handle}goal{goal}", op=strategy.op,
                            innate=True, priority=strategy.priority))
    return out


def _motor_policies(task: InnateTask) -> list[Rule]:
    """Innate policy: once the motor command is proposed (its preconditions hold), do it."""
    out = []
    for number, _spec in enumerate(task.goals, start=1):
        goal = f"{task.handle}goal{number}"
        for v in _model_ops(task):
            out.append(Rule(RuleKind.POLICY, f"innate*prefer*{task.primitive}*{number}*"
                            f"{_pattern_name(task, v)}", task=task.handle, goal=goal,
                            op=primitive_op(task, v), innate=True))
    return out


def _arg_pattern(arg: Arg) -> Fact:
    """The context fact binding an argument of the task itself (``^arg1(?o)``)."""
    return arg.context_fact()


def _model_ops(task: InnateTask) -> list[Op]:
    """One model template per argument pattern (the relation stays a variable), fewest
    arguments first."""
    seen: dict[tuple[str, ...], Op] = {}
    for v in task.variants:
        seen.setdefault(tuple(a.role for a in v.op.args), Op(v.op.task, tuple(
            Arg(a.role, a.value, "?r" if a.relation else "") for a in v.op.args)))
    return [seen[k] for k in sorted(seen, key=lambda roles: (len(roles), roles))]


def _role_args(task: InnateTask) -> tuple[Arg, ...]:
    """Every argument role the task takes, in any pattern (its slots)."""
    out: dict[str, Arg] = {}
    for template in _model_ops(task):
        for a in template.args:
            out.setdefault(a.role, a)
    return tuple(out.values())


def _pattern_name(task: InnateTask, template: Op) -> str:
    """How rules of one argument pattern are told apart: by arity, or by roles when two
    patterns have as many arguments."""
    same = [t for t in _model_ops(task) if len(t.args) == len(template.args)]
    return str(len(template.args)) if len(same) == 1 else "-".join(a.role for a in template.args)


def _motor_goal_rules(task: InnateTask, goal: str) -> list[Rule]:
    """The goal of running the motor command, one rule per argument pattern (the command
    with the arguments the task was given)."""
    widest = _model_ops(task)[-1]
    rules = []
    for template in _model_ops(task):
        given = {a.role for a in template.args}
        missing = tuple((a.context_fact(),) for a in _role_args(task) if a.role not in given)
        condition = Condition(tuple(a.context_fact() for a in template.args), missing)
        suffix = "" if template is widest else f"*{_pattern_name(task, template)}"
        rules.append(Rule(RuleKind.GOAL_ELABORATION, f"innate*elaborate*{goal}{suffix}",
                          condition, task=task.handle, goal=goal,
                          desired=(executed_fact(Op(task.primitive, template.args)),),
                          innate=True))
    return rules


def _goal_rules(task: InnateTask) -> list[Rule]:
    rules: list[Rule] = []
    stem = task.handle
    for number, spec in enumerate(task.goals, start=1):
        goal = f"{stem}goal{number}"
        args = tuple(a.context_fact() for a in _role_args(task) if _mentioned(a, spec))
        desired = spec.predicates
        if spec.procedural:
            desired = (finished_fact(task.handle),)
        condition = Condition(tuple(dict.fromkeys(args + spec.when.positive + spec.binding)),
                              spec.when.negated)
        if spec.executes_motor:
            rules += _motor_goal_rules(task, goal)
        else:
            rules.append(Rule(RuleKind.GOAL_ELABORATION, f"innate*elaborate*{goal}", condition,
                              task=stem, goal=goal, desired=desired, innate=True))
        rules.append(Rule(RuleKind.SELECT_NEXT_GOAL, f"innate*select*{goal}",
                          Condition(spec.when.positive, spec.when.negated), task=stem,
                          goal=f"{stem}{START}", next_goal=goal, innate=True))
        rules.append(Rule(RuleKind.SELECT_NEXT_GOAL, f"innate*select*{stem}{TERMINAL}*{number}",
                          task=stem, goal=goal, next_goal=f"{stem}{TERMINAL}", innate=True))
    return rules


def _mentioned(arg: Arg, spec: GoalSpec) -> bool:
    if spec.executes_motor:
        return True
    if spec.procedural:
        return False
    terms = {t for p in spec.predicates for t in (p.name, *p.args)}
    return arg.value in terms or arg.relation in terms


def _condition_data(condition: Condition) -> list[str] | None:
    if not condition.positive and not condition.negated:
        return None
    parts = [str(p) for p in condition.positive]
    parts += ["not " + " and ".join(str(p) for p in conj) for conj in condition.negated]
    return parts
