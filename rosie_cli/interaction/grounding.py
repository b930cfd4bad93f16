"""Grounding a message: its referring expressions become entities, a command becomes a task
operator (ch. 5.3.2-5.3.3). Resolution happens when the message is interpreted (and may fail
with nothing changed); entities are created only when it is committed.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from rosie_cli.errors import DialogueError, InputError
from rosie_cli.events import Note
from rosie_cli.grammar.messages import (
    ANY_OBJECT,
    EXISTS,
    Command,
    Determiner,
    GoalPredicate,
    NounPhrase,
    RelationPhrase,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.clarify import Doubt, Unclear
from rosie_cli.interaction.destination import IN, ON, TO, meant_relation, source_relation
from rosie_cli.interaction.endings import end_args
from rosie_cli.interaction.mental_args import recall_args, remember_args
from rosie_cli.interaction.presence import PRESENT, is_room, nobody_in, present
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.interaction.reference import Referent
from rosie_cli.interaction.superlatives import superlative_task
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.semantic import NAME_KEY
from rosie_cli.memory.vocabulary import (
    COMPLEMENT,
    IMAGINED,
    MENTAL_MODIFIERS,
    START_ROLES,
    TIMES,
)
from rosie_cli.memory.working import EntityKind, Origin
from rosie_cli.tasks import teach
from rosie_cli.tasks.ends import END_ROLES
from rosie_cli.tasks.innate import BY_WORD
from rosie_cli.tasks.innate.checks import unfit_amount
from rosie_cli.tasks.innate.communication import (
    MESSAGE,
    QUESTION,
    SENTENCE,
    is_quoted,
    quoted,
)
from rosie_cli.tasks.tcn import ANY, NEGATED

_NOT_TASKS = {"pick": "pick up", "switch": "switch on", "set": "set down"}
NOTHING = "nothing"
#: The relation of a command's substance: "Fill the mug with water." is fill(mug, with water).
WITH = "with"
#: Commands whose new entities are thoughts about this task, not things in the world.
#: "the table is clear", "the sink is empty": nothing on a surface, nothing in a receptacle
_CLEARED = frozenset({"clear", "empty"})
_MENTAL_WORDS = frozenset({"remember", "recall", "ask", "say", "describe"})


def _message(sentence: str, kind: str = MESSAGE) -> Referent:
    """A new message (or question) entity holding a quoted sentence; the quoted sentence is
    part of its description (a task taught with it says it again)."""
    return Referent(None, (kind, quoted(sentence)), phrase=f'"{sentence}"', sentence=sentence)


def _object_np(command: Command, on: bool = False) -> NounPhrase:
    """The object, as far as the command describes it: "a radio from the eastern
    sentry-post" is a radio in that place (not the one in the robot's hand); "a plate from
    the table into the sink" one on the table (``on``: the source is a surface)."""
    obj = command.object
    assert obj is not None
    if command.source is not None and obj.restriction is None:
        return replace(obj, restriction=RelationPhrase(ON if on else IN,
                                                       command.source.target))
    source = command.destination
    if source is not None and source.relation == "from" and obj.restriction is None:
        return replace(obj, restriction=RelationPhrase("in", source.target))
    return obj


@dataclass
class Bound:
    """Referents of one message, materialized into entity handles on commit."""

    referents: list[Referent] = field(default_factory=list)
    handles: dict[int, str] = field(default_factory=dict)
    #: entities it creates last only as long as the instructed task (a mental task's words)
    transient: bool = False

    def add(self, referent: Referent) -> int:
        self.referents.append(referent)
        return len(self.referents) - 1

    def ref(self, referent: Referent) -> str:
        """The placeholder of a referent added (``#2``), which commit makes its handle."""
        return f"#{self.add(referent)}"



class Grounder:
    """Turns the referring expressions of a message into entities, and commands into task
    operators: resolved when the message is interpreted, created when it is committed."""

    def __init__(self, agent: Pupil) -> None:
        self.agent = agent

    def task_op(self, command: Command, bound: Bound) -> Op:
        verb = command.verb
        if verb in _NOT_TASKS:
            raise InputError(f'I don\'t know how to "{verb}" something.',
                             hint=f'Did you mean "{_NOT_TASKS[verb]}"?', text=command.text)
        if command.object is not None and command.object.superlative is not None:
            return superlative_task(self, command, bound)
        innate = BY_WORD.get(verb)
        handle = innate.handle if innate else f"{verb}1"
        bound.transient = bound.transient or verb in _MENTAL_WORDS
        if verb == "remember":
            args = remember_args(self, command, bound)
        elif verb == "recall":
            args = recall_args(self, command, bound)
        else:
            args = self._args(command, bound)
        op = Op(handle, tuple(args))
        self.check_signature(op, command)
        amount = unfit_amount(op)
        if amount is not None:  # a thing, or a number, where a direction or amount belongs
            message, examples = templates.unfit_amount(amount)
            raise DialogueError(message, text=command.text, examples=examples)
        return op

    def _args(self, command: Command, bound: Bound) -> list[Arg]:
        args: list[Arg] = []
        if command.quote is not None:
            kind = QUESTION if command.verb == "ask" else MESSAGE
            args.append(Arg("arg1", self._ref(bound, _message(command.quote, kind))))
        elif command.object is not None:  # with the state it is to be in, if one is said
            np = _object_np(command, self._on_source(command))
            args.append(Arg("arg1", self._ref(bound, self.resolve(np)), command.state or ""))
        constant = _constant(command)
        if constant is not None:
            args.append(Arg("arg1", constant))
        if command.recipient is not None:
            relation = "" if command.verb == "ask" else "to"
            args.append(Arg("arg2", self._ref(bound, self.resolve(command.recipient)), relation))
        if command.destination is not None:
            target = self.resolve(command.destination.target)
            relation = self._destination(command, target)
            args.append(Arg("arg2", self._ref(bound, target), relation))
        args.extend(end_args(self, command, bound))
        if command.substance is not None:  # "with water": a constant, as a colour is
            args.append(Arg("arg2", command.substance, WITH))
        return args

    def _on_source(self, command: Command) -> bool:
        """Whether the thing a command takes "from" somewhere is on it (a surface), not in."""
        if command.source is None:
            return False
        target = self.resolve(command.source.target)
        if target.is_new and target.remembered is None:
            raise DialogueError(f'I don\'t know of {command.source.target.text}.',
                                text=command.text,
                                examples=("Move a plate from the table into the sink.",))
        return source_relation(target, self.agent.memory) == ON

    def _destination(self, command: Command, target: Referent) -> str:
        """A destination's relation; what ``to`` means is decided by the target (it may be
        truly ambiguous: then the agent asks)."""
        assert command.destination is not None
        if command.destination.relation != TO:
            return command.destination.relation
        relation = meant_relation(command, target, self.agent.memory, self.agent.ontology)
        if relation is None:
            what = target.phrase
            if target.handle is not None and what.lower() in ("", "it", "this"):
                what = f"the {self.agent.describer.entity(target.handle)}"
            raise Unclear(Doubt.RELATION, templates.relation_question(what), (ON, IN))
        return relation

    @staticmethod
    def _ref(bound: Bound, referent: Referent) -> str:
        return bound.ref(referent)

    def check_signature(self, op: Op, command: Command) -> None:
        tcn = self.agent.tcns.get(op.task)
        if tcn is None:
            return
        expected = set(tcn.signature())
        # an end clause the task was not taught with is a modifier, not an argument (ch. 9.3)
        given = {a.role for a in op.args} - (MODIFIER_ROLES - expected)
        if innate := BY_WORD.get(command.verb):
            allowed = [{a.role for a in v.op.args} for v in innate.variants]
            if given in allowed:
                return
        elif given <= expected and expected - given <= tcn.optional_roles():
            return  # what it leaves out only says where to look ("Fetch a stapler.")
        word = tcn.word
        if "arg1" in expected and "arg1" not in given:
            raise DialogueError(f"What should I {word}?", text=command.text)
        if "arg2" in expected and "arg2" not in given:
            raise DialogueError(f"Where should I {word} it?", text=command.text,
                                hint=f'Say where, e.g. "{word.capitalize()} the mug onto the '
                                     'table."')
        extra = f" {command.destination.relation} something" if command.destination else ""
        raise DialogueError(f"I don't know how to {word} something{extra}.",
                            text=command.text)

    def resolve(self, np: NounPhrase) -> Referent:
        if np.determiner is Determiner.NO:  # only a goal quantifies (avoid.py)
            raise DialogueError(f'"{np.text.capitalize()}" refers to nothing: I can only learn '
                                'it in the goal of a task.', text=np.text,
                                examples=("The goal is that no objects are on the table.",))
        return self.agent.resolver.resolve(np)

    def predicate(self, p: GoalPredicate, bound: Bound) -> Fact:
        subject = f"#{bound.add(self.resolve(p.subject))}"
        if p.object is not None:
            if p.negated:
                raise InputError("I can't learn a goal that a relation does not hold yet.",
                                 text=p.subject.text)
            if p.object.determiner is Determiner.SUBSTANCE:  # "contains water": a constant
                return Fact(p.name, (subject, p.object.head or ""))
            return Fact(p.name, (subject, f"#{bound.add(self.resolve(p.object))}"))
        name = COMPLEMENT.get(p.name, p.name) if p.negated else p.name
        return Fact(name, (subject,))

    def condition(self, p: GoalPredicate, bound: Bound) -> list[Fact]:
        """The facts of a condition. ``there is a NP``: something in mind fits the description
        and is more than a description; what fits nothing in mind stays hypothetical (creating
        it would make the condition true by itself)."""
        if p.always:
            raise InputError('"Always" belongs in a goal to keep, not in a condition.',
                             text=p.subject.text)
        if p.subject.determiner is Determiner.NO:
            return self._nothing(p, bound)
        if p.name == PRESENT and p.object is None:
            return present(p, bound, self.resolve)
        if p.name != EXISTS and p.negated and (p.object is not None or
                                               p.name not in COMPLEMENT):
            # "if the mug is not in the cooler", "if the fork is not a utensil": what does
            # not hold now (a state with an opposite is that opposite: "not open" is closed)
            held = self.predicate(replace(p, negated=False), bound)
            return [Fact(NEGATED + held.name, held.args)]
        if p.name != EXISTS:
            return [self.predicate(p, bound)]
        referent = self.agent.resolver.in_mind(p.subject)
        slot = f"#{bound.add(referent)}"
        return [*(Fact(w, (slot,)) for w in referent.words), Fact(NEGATED + IMAGINED, (slot,))]

    def _nothing(self, p: GoalPredicate, bound: Bound) -> list[Fact]:
        """``if the table is empty``, ``if nothing is on the table``: no entity at all stands
        in the relation to it (a description of what is not there is not read); a room is
        empty when no person is in it."""
        if p.object is None or p.subject.head != ANY_OBJECT or p.subject.adjectives:
            raise DialogueError("I can only test that nothing at all is somewhere, e.g. \"if "
                                "the table is empty\".", text=p.subject.text,
                                examples=("If the table is empty, then scan.",
                                          "If nothing is on the table, then scan."))
        target = self.resolve(p.object)
        if is_room(target, self.agent.memory):  # "if the current location is empty"
            return nobody_in(p.object, lambda: f"#{bound.add(target)}")
        relation = source_relation(target, self.agent.memory) if p.subject.text in _CLEARED \
            else p.name
        return [Fact(NEGATED + relation, (ANY, f"#{bound.add(target)}"))]

    def materialize(self, op: Op, bound: Bound) -> Op:
        self.create(bound)
        return Op(op.task, tuple(Arg(a.role, _handle(a.value, bound), a.relation)
                                 for a in op.args))

    def materialize_fact(self, f: Fact, bound: Bound) -> Fact:
        self.create(bound)
        return Fact(f.name, tuple(_handle(a, bound) for a in f.args))

    def create(self, bound: Bound) -> None:
        for index, referent in enumerate(bound.referents):
            if index in bound.handles:
                continue
            if referent.handle is not None:
                bound.handles[index] = referent.handle
                continue
            if referent.hypothetical:
                bound.handles[index] = f"there?{index}"
                continue
            if referent.remembered is not None:
                snapshot, remembered = referent.remembered
                if remembered.handle not in self.agent.memory:
                    self.agent.rooms.restore(remembered, snapshot.waypoint)
                    self.agent.body.anchoring.recompute_spatial()
                bound.handles[index] = remembered.handle
                continue
            same = next((bound.handles[i] for i, r in enumerate(bound.referents[:index])
                         if r.is_new and r.words == referent.words and i in bound.handles
                         and r.sentence is None and not r.hypothetical), None)
            if same is not None and referent.sentence is None:
                bound.handles[index] = same
                continue
            bound.handles[index] = self.new_entity(referent)
            if bound.transient or referent.sentence is not None:
                self.agent.mind.keep_for_task(bound.handles[index])

    def new_entity(self, referent: Referent) -> str:
        """A new entity from a description: its categories with their supercategories and
        affordances (ch. 5.1); a proper name that is not a place names a person."""
        if referent.sentence is not None:
            same = self._implicit_message(referent.sentence)
            if same is not None:  # the very question the task asks: asking it is asking that
                return same
            words = [w for w in referent.words if not is_quoted(w)] or [MESSAGE]
            message = self.agent.memory.new_entity(EntityKind.MESSAGE, Origin.DESCRIBED, words)
            self.agent.memory.add_fact(Fact(SENTENCE, (message.handle, referent.sentence)))
            return message.handle
        ontology = self.agent.ontology
        words = list(referent.words)
        if referent.name is not None and not any(w in ontology for w in words):
            words.append("person")
        expanded = [*ontology.kinds(words), *(w for w in words if w not in ontology)]
        person = "person" in expanded
        entity = self.agent.memory.new_entity(
            EntityKind.PERSON if person else EntityKind.OBJECT, Origin.DESCRIBED,
            dict.fromkeys(expanded))
        if referent.name is not None:
            self.agent.memory.add_fact(Fact("name", (entity.handle, referent.name)))
        if set(referent.words) & MENTAL_MODIFIERS:
            self.agent.memory.add_fact(Fact(IMAGINED, (entity.handle,)))
        self.agent.memory.unseen_states(entity.handle)
        return entity.handle

    def _implicit_message(self, sentence: str) -> str | None:
        """A message a running task already holds (its implicit argument) with this sentence."""
        memory = self.agent.memory
        for f in memory.state().named(SENTENCE):
            if f.args[1] == sentence and memory.entity(f.args[0]).origin is Origin.IMPLICIT:
                return f.args[0]
        return None

    def mention(self, bound: Bound) -> None:
        """Add the message's referents to the dialogue, the first one (the object of a command,
        the subject of a goal) last, so that it is the one "it" refers to next."""
        for index, referent in enumerate(bound.referents):
            if referent.note:
                self.agent.events.emit(Note(referent.note))
        for index in reversed(range(len(bound.referents))):
            if not bound.referents[index].hypothetical:
                self.agent.dialogue.mention(bound.handles[index])

    def words(self, bound: Bound) -> dict[str, tuple[str, ...]]:
        out: dict[str, tuple[str, ...]] = {}
        for index, referent in enumerate(bound.referents):
            handle = bound.handles[index]
            words = referent.words
            name = referent.name or (self.agent.memory.name_of(handle)
                                     if handle in self.agent.memory else None)
            if not words and name:  # "the lab": the place of that name, every time
                words = (NAME_KEY + name,)
            out.setdefault(handle, words)
        return out

    def ensure_tcn(self, verb: str, op: Op) -> None:
        if op.task not in self.agent.tcns:
            self.agent.tcns[op.task] = teach.new_tcn(verb, op)


#: every clause that modifies when a task is done: no argument the task was taught with
MODIFIER_ROLES = END_ROLES | START_ROLES | {TIMES}


def _handle(value: str, bound: Bound) -> str:
    """A referent placeholder (``#2``) becomes its entity handle; constants stay."""
    return bound.handles[int(value[1:])] if value.startswith("#") else value


def _constant(command: Command) -> str | None:
    """The concept or measure argument of a command: ``left``, ``north``, ``2 meters``,
    ``right 45 degrees``, ``-1 meters`` (driving backward)."""
    measure = str(command.measure) if command.measure is not None else None
    if command.concept in ("forward", "backward"):
        if measure is None:
            return None
        return f"-{measure}" if command.concept == "backward" else measure
    if command.concept is not None and measure is not None:
        return f"{command.concept} {measure}"
    return command.concept or measure

