"""From a parse tree to a message: one method per construction, each returning frozen data."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, get_args

from lark import Token, Tree, v_args
from lark.tree import Meta

from rosie_cli.errors import ParseError, Span
from rosie_cli.grammar.blocks import BlockBuilder
from rosie_cli.grammar.clauses import has_token, is_token
from rosie_cli.grammar.lexicon import Lexicon, Table, WordClass
from rosie_cli.grammar.messages import (
    Answer,
    ClockTime,
    Command,
    Control,
    Determiner,
    Done,
    GoalPredicate,
    ListEnd,
    ListStart,
    Measure,
    Message,
    NounPhrase,
    Placement,
    RelationPhrase,
    Start,
    Statement,
    TaskControl,
    Unknown,
    YesNo,
)
from rosie_cli.grammar.modifiers import ModifierBuilder
from rosie_cli.grammar.questions import QuestionBuilder
from rosie_cli.grammar.repeats import RepeatBuilder

_DETERMINERS = {"the": Determiner.THE, "a": Determiner.A, "this": Determiner.THIS}


class _Please:
    """Marker for courtesy and sequence words ("please", "could you", "first", "then"); they
    carry no meaning."""


class _Of:
    """The owner phrase of a noun phrase, before it is folded into it."""

    def __init__(self, np: NounPhrase) -> None:
        self.np = np


#: the most times a task is repeated ("... a hundred times")


@v_args(meta=True)
class MessageBuilder(RepeatBuilder, ModifierBuilder, BlockBuilder, QuestionBuilder):
    """Builds the message of one sentence; ``sentence`` is the original text (for spans)."""

    def __init__(self, lexicon: Lexicon, sentence: str) -> None:
        super().__init__()
        self.lexicon = lexicon
        self.sentence = sentence

    def build(self, tree: Tree) -> Message:
        message = self.transform(tree)
        if not isinstance(message, get_args(Message)):
            raise ParseError("I could not make sense of that sentence.", text=self.sentence)
        return message

    # ---- helpers ------------------------------------------------------------------------
    def _text(self, meta: Meta) -> str:
        if getattr(meta, "empty", True):
            return ""
        return self.sentence[meta.start_pos:meta.end_pos]

    def _word(self, word_class: WordClass, token: Token) -> str:
        return self.lexicon.meaning(word_class, str(token))

    @staticmethod
    def _strip(children: list[Any]) -> list[Any]:
        return [c for c in children if not isinstance(c, _Please)]

    def _verb(self, token: Token, particle: Token | None = None, after: str | None = None
              ) -> str:
        """The task a verb means; with a particle, the phrasal verb's; ``after``: the meaning
        of the word right after the verb ("drive to" is going somewhere)."""
        if after is not None:
            sense = self.lexicon.table(Table.SENSES, f"{token} {after}")
            if sense is not None:
                return sense
        if particle is None:
            return self._word(WordClass.VERB, token)
        phrase = f"{str(token).lower()} {str(particle).lower()}"
        if phrase not in self.lexicon.phrasal_verbs:
            start = particle.start_pos or 0
            raise ParseError(
                f'I don\'t know the verb "{phrase}".',
                text=self.sentence, span=Span(start, start + len(particle)),
                examples=("Pick up the green mug.", "Turn on the light switch."),
            )
        return self.lexicon.phrasal_verbs[phrase]

    def _recipient(self, verb: str, person: NounPhrase, **rest: Any) -> Command:
        """``Ask Mary the drink``: the person asked; for any other verb the person is where
        it goes ("Give Mary the soda." is "Give the soda to Mary.")."""
        if self.lexicon.table(Table.RECIPIENT_VERBS, verb) is not None:
            return Command(verb, recipient=person, **rest)
        return Command(verb, destination=RelationPhrase("to", person), **rest)

    # ---- sentences ----------------------------------------------------------------------
    def start(self, meta: Meta, children: list[Any]) -> Message:
        return children[0]

    def please(self, meta: Meta, children: list[Any]) -> _Please:
        return _Please()

    def opening(self, meta: Meta, children: list[Any]) -> _Please:
        return _Please()

    def command(self, meta: Meta, children: list[Any]) -> Command:
        parts = self._strip(children)
        start = next((p for p in parts if isinstance(p, Start)), None)
        action: Command = next(p for p in parts if isinstance(p, Command))
        until = next((p for p in parts if isinstance(p, GoalPredicate)), None)
        end = next((p.clock for p in parts if isinstance(p, ClockTime)), None)
        times = next((p for p in parts if isinstance(p, int)), 1)
        return replace(action, until=until, start=start, times=times, text=self.sentence,
                       end_clock=end)

    def bare_action(self, meta: Meta, children: list[Any]) -> Command:
        (verb,) = children
        return Command(self._verb(verb))

    def object_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, obj = children
        return Command(self._verb(verb), obj)

    def destination_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, obj, dest = children
        return Command(self._verb(verb), obj, dest)

    def place_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, dest = children
        return Command(self._verb(verb, after=dest.relation), None, dest)

    def particle_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, particle = children
        return Command(self._verb(verb, particle))

    def particle_first_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, particle, obj, *rest = children
        return Command(self._verb(verb, particle), obj, rest[0] if rest else None)

    def particle_last_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, obj, particle, *rest = children
        return Command(self._verb(verb, particle), obj, rest[0] if rest else None)

    def turn_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, direction, *rest = children
        return Command(self._verb(verb), concept=self._word(WordClass.TURN_DIRECTION, direction),
                       measure=rest[0] if rest else None)

    def cardinal_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, cardinal = children
        concept = self._word(WordClass.CARDINAL, cardinal)
        return Command(self._verb(verb, after=concept), concept=concept)

    def measure_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, *rest = children
        motion = next((c for c in rest if is_token(c, "MOTION")), None)
        measure = next(c for c in rest if isinstance(c, Measure))
        concept = self._word(WordClass.MOTION, motion) if motion is not None else None
        return Command(self._verb(verb, after=concept), concept=concept, measure=measure)

    def duration_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, measure = children
        return Command(self._verb(verb), measure=measure)

    def complement_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Keep the door closed.``: a task about an object and the state it is to be in."""
        verb, np, state = children
        return Command(self._verb(verb), object=np, state=self._word(WordClass.STATE, state))

    def clause_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Ensure a sentry is present.``: a task whose argument is a clause, the thing and
        the state (ch. 10.1: ensure(e_sentry, p_present)), as ``Keep the door closed.``."""
        verb, np, _be, state = children
        return Command(self._verb(verb), object=np, state=self._word(WordClass.STATE, state))

    def object_duration_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Observe Bob for three minutes.``: a task with how long it goes on."""
        verb, np, measure = children
        return Command(self._verb(verb), object=np, duration=measure)

    def _quote_verb(self, token: Token) -> str:
        """``tell`` with a quoted sentence is saying it."""
        return self.lexicon.table(Table.QUOTE_VERBS, str(token)) or self._verb(token)

    def quote_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, *rest = children
        quote = next(c for c in rest if is_token(c, "QUOTE"))
        destination = next((c for c in rest if isinstance(c, RelationPhrase)), None)
        return Command(self._quote_verb(verb), destination=destination,
                       quote=self._quote(quote))

    def ask_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, person, quote = children
        return self._recipient(self._quote_verb(verb), person, quote=self._quote(quote))

    def recipient_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, person, obj = children
        return self._recipient(self._verb(verb), person, object=obj)

    def remember_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Remember A as B``, ``Remember that A is B``."""
        permanently = has_token(children, "PERMANENTLY")
        verb, obj, alias = [c for c in children
                            if not (is_token(c, "PERMANENTLY") or is_token(c, "BE"))]
        return Command(self._verb(verb), obj, alias=alias, permanently=permanently)

    def when_action(self, meta: Meta, children: list[Any]) -> Command:
        verb, obj, cue = children
        return Command(self._verb(verb), obj, when=cue)

    def with_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Fill the mug with water.``: a task with a substance (a constant)."""
        verb, obj, kind = children
        return Command(self._verb(verb), obj, substance=self._substance(kind))

    def _substance(self, token: Token) -> str:
        """A bare mass noun ("water", "milk"); a plural ("forks") is no substance."""
        meaning = self.lexicon.table(Table.MASS_NOUNS, str(token))
        if meaning is None:
            start = token.start_pos or 0
            raise ParseError(f'"{token}" is not a substance: say what it is to be filled with '
                             'or to contain, such as water or milk.', text=self.sentence,
                             span=Span(start, start + len(token)),
                             examples=("Fill the mug with water.",
                                       "The goal is that the cup contains milk."))
        return meaning

    def quote_answer(self, meta: Meta, children: list[Any]) -> Answer:
        return Answer(quote=self._quote(children[0]), text=self.sentence)

    def np_answer(self, meta: Meta, children: list[Any]) -> Answer:
        return Answer(np=children[0], text=self.sentence)

    def placement(self, meta: Meta, children: list[Any]) -> Placement:
        relation, *rest = children
        return Placement(self._relation(relation), rest[0] if rest else None,
                         text=self.sentence)

    def _relation(self, token: Token) -> str:
        word_class = WordClass.DIRECTION if token.type == "DIRECTION" else WordClass.RELATION
        return self._word(word_class, token)

    def _quote(self, token: Token) -> str:
        """The quoted sentence as typed (the parser masked its words)."""
        start, end = token.start_pos or 0, token.end_pos or 0
        quoted = self.sentence[start + 1:end - 1].strip()
        if not quoted:  # nothing to say, ask or answer
            raise ParseError("There is nothing in the quotation: put the sentence between the "
                             "quotes.", text=self.sentence, span=Span(start, end),
                             examples=('Say "The meeting is at 1:00." to Alice.',))
        return quoted

    def until(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        return children[0]

    def measure(self, meta: Meta, children: list[Any]) -> Measure:
        number, unit = children
        value = str(number) if number.type == "DIGITS" else self._word(WordClass.NUMBER, number)
        return Measure(float(value), self._word(WordClass.UNIT, unit))

    def object(self, meta: Meta, children: list[Any]) -> NounPhrase:
        return children[0]

    def destination(self, meta: Meta, children: list[Any]) -> RelationPhrase:
        relation, target = children
        return RelationPhrase(self._relation(relation), target)

    def statement(self, meta: Meta, children: list[Any]) -> Statement:
        return Statement(children[0], text=self.sentence)

    def unknown(self, meta: Meta, children: list[Any]) -> Unknown:
        return Unknown(text=self.sentence)

    def done(self, meta: Meta, children: list[Any]) -> Done:
        return Done(text=self.sentence)

    def list_start(self, meta: Meta, children: list[Any]) -> ListStart:
        return ListStart(text=self.sentence)

    def list_end(self, meta: Meta, children: list[Any]) -> ListEnd:
        return ListEnd(text=self.sentence)

    def task_control(self, meta: Meta, children: list[Any]) -> TaskControl:
        word, verb, *particle = children
        control = Control.INTERRUPT if str(word).lower() == "interrupt" else Control.CONTINUE
        return TaskControl(control, self._verb(verb, *particle), text=self.sentence)

    def yes_no(self, meta: Meta, children: list[Any]) -> YesNo:
        return YesNo(children[0].type == "YES", text=self.sentence)

    # ---- referring expressions ----------------------------------------------------------
    def described_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        det, *middle = children
        return self._described(meta, _DETERMINERS[self._word(WordClass.DET, det)], middle)

    def superlative_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        """``the heaviest red block``: a description with a superlative (ch. 5.4)."""
        superlative, *middle = children
        return self._described(meta, Determiner.THE, middle,
                               self._word(WordClass.SUPERLATIVE, superlative))

    def _described(self, meta: Meta, determiner: Determiner, middle: list[Any],
                   superlative: str | None = None) -> NounPhrase:
        """The noun phrase of a determiner and ``middle``: adjectives, the noun, then the
        optional restriction and owner."""
        owner = middle.pop() if middle and isinstance(middle[-1], _Of) else None
        restriction = middle.pop() if middle and isinstance(middle[-1], RelationPhrase) else None
        noun = middle.pop()
        return NounPhrase(
            determiner,
            head=self._word(WordClass.NOUN, noun),
            adjectives=tuple(middle),
            restriction=restriction,
            text=self._text(meta),
            of=owner.np if owner is not None else None,
            superlative=superlative,
        )

    def kind_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        """A bare mass or plural noun is the kind: ``juice``, ``forks`` read as ``a juice``,
        ``a fork``."""
        middle = list(children)
        owner = middle.pop() if middle and isinstance(middle[-1], _Of) else None
        restriction = middle.pop() if middle and isinstance(middle[-1], RelationPhrase) else None
        noun = middle.pop()
        colors = tuple(self._word(WordClass.COLOR, c) for c in middle)
        return NounPhrase(
            Determiner.A, head=self._word(WordClass.KIND, noun), adjectives=colors,
            restriction=restriction, text=self._text(meta),
            of=owner.np if owner is not None else None,
        )

    def owned_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        """``Mary's preferred drink`` is ``the preferred drink of Mary``."""
        owner, *adjectives, noun = children
        name = owner.value[:owner.value.rindex("'")] if "'" in owner.value else owner.value
        of = NounPhrase(Determiner.NAME, name=self._word(WordClass.OWNER, owner),
                        text=self.sentence[owner.start_pos:(owner.start_pos or 0) + len(name)])
        return NounPhrase(Determiner.THE, head=self._word(WordClass.NOUN, noun),
                          adjectives=tuple(adjectives), text=self._text(meta), of=of)

    def of(self, meta: Meta, children: list[Any]) -> _Of:
        return _Of(children[0])

    def nothing_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        return NounPhrase(Determiner.THE, head="nothing", text=self._text(meta))

    def pronoun_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        return NounPhrase(Determiner.IT, text=self._text(meta))

    def name_np(self, meta: Meta, children: list[Any]) -> NounPhrase:
        name = children[-1]
        return NounPhrase(Determiner.NAME, name=self._word(WordClass.NAME, name),
                          text=self._text(meta))

    def adjective(self, meta: Meta, children: list[Any]) -> str:
        (token,) = children
        word_class = {"COLOR": WordClass.COLOR, "MODIFIER": WordClass.MODIFIER,
                      "STATE": WordClass.STATE}[token.type]
        return self._word(word_class, token)

    def restriction(self, meta: Meta, children: list[Any]) -> RelationPhrase:
        relation, target = children
        return RelationPhrase(self._word(WordClass.RELATION, relation), target)
