"""Many learned rules, generated deterministically: knowledge of hundreds of taught tasks.

Each lesson below is taught for real, once, in a fresh kitchen, under a stand-in verb
(``zorp``); the knowledge it leaves (the task's network, its rules, its verb) is then copied
under new verbs (``babab``, ``dukuf``, ...), one copy per task, round the lessons in turn, until
the learned rules reach the count asked for. Each copy is the knowledge the lesson teaches a
fresh agent under that verb (taught after the others, its search could use one of them
instead); rules about innate tasks (the policies of pick-up) are shared and counted once.
``Generated.merged()`` is it as one knowledge file (3.7 MB at 5,000 rules).

``move`` itself is taught for real first (ch. 7.5: onto the table, then into the drawer), so
a short activity (``Move the mug into the fridge.``) runs on policies alone whatever else is
known: :func:`decision_ms` times its decisions against the number of learned rules.
"""

from __future__ import annotations

import itertools
import math
import re
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path

from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.memory.persistence import Knowledge, parse_knowledge
from rosie_cli.memory.procedural import RuleStore
from rosie_cli.session import Session, SessionConfig

#: The verb each lesson is taught under, replaced by the copies' verbs.
STAND_IN = "zorp"

#: Lessons: what the instructor says to teach a task (``{v}``: its verb), then uses it once.
LESSONS: tuple[tuple[str, ...], ...] = (
    ("{v} the fork onto the table.", "Yes.", "The only goal is that the fork is on the table.",
     "{v} the mug onto the counter."),
    ("{v} the soda.", "Yes.",
     "The only goal is that the soda is in the fridge and the fridge is closed.",
     "{v} the ketchup."),
    ("{v} the blue cup.", "Yes.", "The goal is that the cup is in the garbage.", "You are done.",
     "{v} the apple."),
    ("{v} the mug into the cupboard.", "Yes.", "The only goal is that the mug is in the cupboard.",
     "{v} the fork into the cupboard."),
    ("{v} the table.", "Yes.", "The only goal is that no objects are on the table."),
    ("{v} the fork into the drawer.", "Yes.",
     "The only goal is that the fork is in the drawer and the drawer is closed."),
)

#: move, taught as in the move transcript (ch. 7.5)
MOVE = ("Move the fork onto the table.", "The only goal is that the fork is on the table.",
        "Move the fork into the drawer.")
#: The activity timed: policies all the way down (no search, no question).
ACTIVITY = ("Move the mug into the fridge.",)
#: About the rule counts of issue 14.
COUNTS = (250, 1000, 2500, 5000)

_CONSONANTS = "bdfgklmnprtvz"
_VOWELS = "aeiou"


def verbs(count: int, lexicon: Lexicon | None = None) -> list[str]:
    """``count`` new verbs (consonant, vowel, consonant, vowel, consonant), in a fixed order
    spread over the alphabet, none a word the lexicon knows."""
    known = (lexicon or Lexicon.load()).words() | {STAND_IN}
    shapes = list(itertools.product(_CONSONANTS, _VOWELS, _CONSONANTS, _VOWELS, _CONSONANTS))
    stride = 7919  # a prime not dividing the number of shapes: every shape once
    out: list[str] = []
    for index in range(len(shapes)):
        word = "".join(shapes[(index * stride) % len(shapes)])
        if word not in known:
            out.append(word)
            if len(out) == count:
                return out
    raise ValueError(f"no {count} new verbs of five letters")


def teach(lines: Sequence[str], verb: str = STAND_IN, world: str | None = None) -> Knowledge:
    """The knowledge a fresh agent has after being told ``lines`` (``{v}``: ``verb``)."""
    session = Session(SessionConfig(world=world))
    try:
        for line in lines:
            session.say(line.format(v=verb.capitalize()))
        return Knowledge.of(session.agent)
    finally:
        session.sim.close()


@cache
def _lesson_text(index: int) -> str:
    return teach(LESSONS[index]).to_json()


@cache
def _move_text() -> str:
    return teach(MOVE).to_json()


_STAND_IN = re.compile(rf"(?<![a-z]){STAND_IN}(?![a-z])")


def renamed(text: str, verb: str) -> Knowledge:
    """A lesson's knowledge (as JSON) under another verb, checked like any knowledge file."""
    return parse_knowledge(_STAND_IN.sub(verb, text), f"lesson as {verb}")


@dataclass
class Generated:
    """Knowledge of many taught tasks, with move's first."""

    parts: list[Knowledge] = field(default_factory=list)
    rules: int = 0
    tasks: int = 0

    def install(self, session: Session) -> None:
        """Into the session's agent, the verbs last (one parser for them all)."""
        verbs_taught: dict[str, str] = {}
        for part in self.parts:
            verbs_taught.update(part.verbs)
            replace(part, verbs={}).install(session.agent)
        session.agent.learn_verbs(sorted(verbs_taught))

    def merged(self) -> Knowledge:
        """One knowledge value of it all (what ``--knowledge`` would load)."""
        out = Knowledge()
        store = RuleStore()  # named as installing them names them
        for part in self.parts:
            out.tasks.update(part.tasks)
            store.extend(part.rules)
            out.verbs.update(part.verbs)
        out.rules = list(store)
        return out


def generate(rules: int) -> Generated:
    """Move's knowledge and copies of the lessons until about ``rules`` learned rules."""
    store = RuleStore()
    move = parse_knowledge(_move_text(), "move")
    out = Generated([move], _added(store, move), 1)
    words = iter(verbs(max(1, rules)))  # fewer tasks than rules: enough verbs
    for index in itertools.cycle(range(len(LESSONS))):
        if out.rules >= rules:
            return out
        part = renamed(_lesson_text(index), next(words))
        out.parts.append(part)
        out.rules += _added(store, part)
        out.tasks += 1
    raise AssertionError("unreachable")


def _added(store: RuleStore, part: Knowledge) -> int:
    """How many of the part's rules are new to ``store`` (added to it)."""
    return sum(1 for rule in part.rules if store.add(rule) is not None)


@dataclass(frozen=True)
class Timed:
    """One activity after the generated knowledge: learned rules, decisions and their time."""

    rules: int
    decisions: int
    decision_ms: float
    activity_s: float
    said: tuple[str, ...]


def run_activity(generated: Generated, world: str | None = None,
                 activity: Sequence[str] = ACTIVITY) -> Timed:
    """The activity in a fresh session that knows ``generated``, its decisions timed."""
    session = Session(SessionConfig(world=world))
    try:
        generated.install(session)
        stats = session.agent.runtime.decision_stats
        decisions, total = stats.decisions, stats.total_s
        began = time.perf_counter()
        said: list[str] = []
        for line in activity:
            said += [str(e) for e in session.say(line)]
        elapsed = time.perf_counter() - began
        count = stats.decisions - decisions
        mean = (stats.total_s - total) / count * 1000 if count else 0.0
        return Timed(len(session.agent.rules.learned()), count, mean, elapsed, tuple(said))
    finally:
        session.sim.close()


def decision_ms(counts: Sequence[int] = COUNTS, objects: int = 0,
                repeats: int = 1) -> list[dict[str, float]]:
    """``[{"n", "decision_ms"}]``: learned rules against a decision's mean wall time over the
    activity (the least of ``repeats`` runs), in the kitchen (with ``objects`` blocks more:
    :func:`kitchen_with`)."""
    out: list[dict[str, float]] = []
    with tempfile.TemporaryDirectory() as folder:
        world = None
        if objects:
            path = Path(folder) / f"kitchen-{objects}.world"
            path.write_text(kitchen_with(objects), encoding="utf-8")
            world = str(path)
        for count in counts:
            generated = generate(count)
            runs = [run_activity(generated, world) for _ in range(max(1, repeats))]
            out.append({"n": runs[0].rules,
                        "decision_ms": round(min(r.decision_ms for r in runs), 3)})
    return out


#: The kitchen made longer to the east, where the things added stand on the floor.
_LENGTH = 11.0
_GRID = (6.4, 10.6, 0.4, 5.6)  # x from, x to, y from, y to
_COLORS = ("red", "green", "blue", "yellow", "white", "black")


def kitchen_with(extra: int) -> str:
    """The kitchen's world file, its room longer to the east, with ``extra`` small blocks on
    the floor there, on a grid with a fixed jitter (so none hides another behind it): a
    bigger belief state, nothing the activity names, nothing in its way."""
    from importlib import resources

    text = resources.files("rosie_cli.world.data").joinpath("kitchen.world").read_text("utf-8")
    text = text.replace('name = "kitchen"', f'name = "kitchen-{extra}"', 1)
    text = text.replace("center = [3.0, 3.0]\nsize = [6.0, 6.0]",
                        f"center = [{_LENGTH / 2}, 3.0]\nsize = [{_LENGTH}, 6.0]", 1)
    text = text.replace("chain = [[0.0, 0.0], [0.0, 6.0], [6.0, 6.0], [6.0, 0.0], [0.0, 0.0]]",
                        f"chain = [[0.0, 0.0], [0.0, 6.0], [{_LENGTH}, 6.0], [{_LENGTH}, 0.0], "
                        "[0.0, 0.0]]", 1)
    x0, x1, y0, y1 = _GRID
    side = max(1, math.ceil(math.sqrt(extra)))
    dx, dy = (x1 - x0) / side, (y1 - y0) / side
    lines = [text]
    for index in range(extra):
        i, j = divmod(index, side)
        jitter = ((index * 37) % 11 - 5) / 10 * dx * 0.4, ((index * 53) % 13 - 6) / 12 * dy * 0.4
        x, y = x0 + dx * (i + 0.5) + jitter[0], y0 + dy * (j + 0.5) + jitter[1]
        lines += ["", "[[objects]]", f'id = "block{index + 1}"', 'category = "block"',
                  f'color = "{_COLORS[index % len(_COLORS)]}"', f"at = [{x:.3f}, {y:.3f}, 0.0]",
                  "size = [0.08, 0.08, 0.08]"]
    return "\n".join(lines) + "\n"
