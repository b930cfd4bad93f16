"""The one error hierarchy of rosie_cli.

The core raises these; only the faces (REPL, script runner, dump/diff) catch them and show
them to a person. Every error carries a message meant for that person, and where it helps,
the part of the input it is about and a few example inputs that would have worked.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Span:
    """A character range ``[start, end)`` in the text an error is about."""

    start: int
    end: int


@dataclass
class RosieError(Exception):
    """Base of every error rosie_cli raises on purpose."""

    message: str
    hint: str = ""
    examples: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        Exception.__init__(self, self.message)

    def __str__(self) -> str:
        return self.message


@dataclass
class InputError(RosieError):
    """Something the instructor said that the agent cannot take in; the session goes on."""

    text: str = ""
    span: Span | None = None
    #: every part of the input the error is about, in order, when there are several (two
    #: unknown words, two nouns without a determiner); ``span`` is the first of them
    others: tuple[Span, ...] = field(default_factory=tuple)
    #: the input corrected ("Move the fork onto the table."): shown every time, unlike the
    #: examples, which say what can be said at all
    corrections: tuple[str, ...] = field(default_factory=tuple)

    def spans(self) -> tuple[Span, ...]:
        """Every marked part of the input, in order."""
        return (self.span, *self.others) if self.span is not None else ()

    def marked(self) -> str:
        """The input with each offending part marked by ``^`` under its whole word(s)."""
        if self.span is None or not self.text:
            return self.text
        carets = [" "] * max(span.end for span in self.spans())
        for span in self.spans():
            carets[span.start:span.start + max(1, span.end - span.start)] = \
                "^" * max(1, span.end - span.start)
        return f"{self.text}\n{''.join(carets).rstrip()}"


@dataclass
class UnknownWordError(InputError):
    """A word that is not in the lexicon."""

    word: str = ""


@dataclass
class ParseError(InputError):
    """A sentence the grammar does not accept."""


@dataclass
class ReferenceError_(InputError):
    """A referring expression that refers to nothing the agent can use."""


@dataclass
class DialogueError(InputError):
    """A well-formed message that makes no sense where the dialogue is now."""


@dataclass
class FileProblem(RosieError):
    """A file that is missing, unreadable, corrupt or of an unknown version."""

    path: str = ""
    line: int | None = None

    def located(self) -> str:
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        return f"{where}: {self.message}" if where else self.message


@dataclass
class WorldFileError(FileProblem):
    """A world file (native or ``.info``) that cannot be loaded."""


@dataclass
class KnowledgeFileError(FileProblem):
    """A knowledge file that cannot be read or written; nothing was overwritten."""


@dataclass
class ScriptFileError(FileProblem):
    """A script file that cannot be read."""


@dataclass
class ExperimenterError(RosieError):
    """A ``!CMD`` line that names an unknown object or makes no sense."""

    command: str = ""


@dataclass
class UsageError(RosieError):
    """A command-line or meta-command used wrongly."""


@dataclass
class InternalError(RosieError):
    """A bug in rosie_cli met while doing an instruction: the Session caught it, stopped the
    agent and put its knowledge back as it was before the instruction; the session goes on."""

    kind: str = ""


@dataclass
class ExportError(RosieError):
    """A planning problem that cannot be written as PDDL (or none to write yet)."""
