"""Running scripts without a terminal (the original Rosie test-script format).

One instructor utterance per line; ``#`` starts a comment; blank lines are ignored. When the
agent asks, the next utterance answers it. ``!CMD`` is an experimenter's action on the world,
done while the agent waits for input: a native verb (``!place fork1 on table1``) or the
original harness's form (``!CMD move soda1_12 wp03 .``, whose result, with what each handle was
read as, follows as an informational line); ``!skip`` ignores the agent's next message (it
becomes an informational line, so a golden check does not compare it).

An experimenter line that fails is a trace line (``! CMD ...: error: ...``, as golden traces
have it) and, for whoever runs the script, an error naming the script and the line
(``errors``: ``rosie run`` writes them to stderr).
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

from rosie_cli.errors import InputError, RosieError, ScriptFileError, UnknownWordError
from rosie_cli.events import AgentSaid, Event, ExperimenterDid, ExperimenterFailed, Note, Rejected
from rosie_cli.faces import trace
from rosie_cli.faces.worlds import worlds_knowing
from rosie_cli.session import Session
from rosie_cli.world.harness import CMD_WORD

SKIP = "skip"


class LineKind(StrEnum):
    UTTERANCE = "utterance"
    EXPERIMENTER = "experimenter"


@dataclass(frozen=True)
class ScriptLine:
    number: int
    kind: LineKind
    text: str


def parse_script(text: str) -> list[ScriptLine]:
    out = []
    for number, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if stripped.startswith("!"):
            out.append(ScriptLine(number, LineKind.EXPERIMENTER, stripped[1:].strip()))
        else:
            out.append(ScriptLine(number, LineKind.UTTERANCE, stripped))
    return out


def read_script(path: Path) -> list[ScriptLine]:
    try:
        return parse_script(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScriptFileError("no such script", path=str(path)) from None
    except (OSError, UnicodeDecodeError) as error:
        raise ScriptFileError(f"cannot read the script: {error}", path=str(path)) from None


class ScriptRunner:
    """Drives a session through script lines, producing trace lines as it goes."""

    def __init__(self, session: Session, verbose: bool = False,
                 sink: Callable[[str], None] | None = None,
                 errors: Callable[[str], None] | None = None) -> None:
        self.session = session
        self.verbose = verbose
        self.sink = sink
        #: told ``SCRIPT:LINE: ...`` of each experimenter line that failed
        self.errors = errors
        self.trace: list[str] = []
        self._skip_next = False
        self._source = "script"

    def run(self, lines: list[ScriptLine], source: str = "script",
            halted: Callable[[], bool] | None = None) -> list[str]:
        """Run the lines of one script (``source`` names it in errors); when ``halted()``
        (Ctrl-C was pressed), stop before the next line."""
        self._source = source
        for line in lines:
            if halted is not None and halted():
                self._emit([Note(f"interrupted: the script stopped before line {line.number}")])
                return self.trace
            self.step(line)
        if self.session.waiting:
            self._emit([Note("the script ended while the agent was waiting for an answer")])
        self._emit([Note(f"the cued change never came: {c.moment} {c.label}: {c.command}")
                    for c in self.session.cues.pending])
        return self.trace

    def step(self, line: ScriptLine) -> None:
        if line.kind is LineKind.EXPERIMENTER:
            self._experiment(line)
            return
        try:
            events = self.session.say(line.text)
        except InputError as error:
            events = [*self.session.pending(), trace.rejected(error, line.text)]
            self._other_world(line, error)
        except RosieError as error:  # a bug the session caught: in the trace, and go on
            events = [*self.session.pending(), Rejected(line.text, error.message)]
        self._emit(events)

    def _other_world(self, line: ScriptLine, error: InputError) -> None:
        """Tell whoever runs the script when its unknown words are names of another built-in
        world's (the script was written for that world)."""
        if self.errors is None or not isinstance(error, UnknownWordError):
            return
        words = [error.text[s.start:s.end] for s in error.spans()]
        current = self.session.sim.spec.name
        worlds = worlds_knowing(words, current)
        if worlds:
            said = ", ".join(f'"{w}"' for w in words)
            others = f" (or {', '.join(worlds[1:])})" if worlds[1:] else ""
            self.errors(f"{self._source}:{line.number}: {said} is a name in the built-in "
                        f"world {worlds[0]}{others}, not in {current}: try --world "
                        f"{worlds[0]}")

    def _experiment(self, line: ScriptLine) -> None:
        if line.text == SKIP:
            self._skip_next = True
            return
        try:
            events = self.session.experiment(line.text)
        except RosieError as error:
            events = [ExperimenterFailed(line.text, error.message)]
            if self.errors is not None:
                self.errors(f"{self._source}:{line.number}: !{line.text}: {error.message}")
        if line.text.upper().split()[:1] == [CMD_WORD]:  # what the handles were read as
            events += [Note(e.result) for e in events if isinstance(e, ExperimenterDid)]
        self._emit(events)

    def _emit(self, events: list[Event]) -> None:
        for event in events:
            if self._skip_next and isinstance(event, AgentSaid):
                self._skip_next = False
                event = Note(f"skipped: {trace.line(event)}")
            text = trace.line(event, self.verbose)
            if text is None:
                continue
            self.trace.append(text)
            if self.sink is not None:
                self.sink(text)


def _golden(golden_path: Path) -> list[str]:
    try:
        return golden_path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise ScriptFileError("no such golden file", path=str(golden_path)) from None


def significant_count(golden_path: Path) -> int:
    """How many lines of the golden trace are compared."""
    return len(trace.significant(_golden(golden_path)))


def check(actual: list[str], golden_path: Path) -> list[str]:
    """A readable diff of the significant lines, empty if the trace matches the golden file."""
    expected = trace.significant(_golden(golden_path))
    got = trace.significant(actual)
    if expected == got:
        return []
    return list(difflib.unified_diff(expected, got, fromfile=str(golden_path),
                                     tofile="this run", lineterm=""))
