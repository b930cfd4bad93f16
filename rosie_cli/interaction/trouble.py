"""The agent's words for what went wrong: what it could not do, why, and what the instructor can
do about it (the issue's rule: a session never derails silently).

A problem (``tasks.stack.Problem``) names the subtask that failed, why its innermost command
failed and what was in the way. The agent says it in one line: "I couldn't go to the storage
room: the brown box is in the way." When it then needs the instructor, the question says what
they can do: tell it the next step, or "Stop.".
"""

from __future__ import annotations

from collections.abc import Mapping

from rosie_cli.interaction.templates import FAILURE_REASONS, Describer, task_word
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import FOR, START_ROLES, TIMES, StateWord
from rosie_cli.memory.working import EntityKind
from rosie_cli.tasks.ends import UNTIL_OBJECT, UNTIL_TIME
from rosie_cli.tasks.execution.stack import Problem
from rosie_cli.tasks.tcn import TaskConceptNetwork
from rosie_cli.world.types import Failure

STOP_HINT = '(Or say "Stop.")'
#: How a relation reads before its argument in a task's description.
_RELATION_WORDS = {"on": "onto", "in": "into"}
_CONTEXT_ROLES = frozenset({"until", UNTIL_OBJECT, "when", "mode", TIMES}) | START_ROLES


class Words:
    """Sentences about problems, in the words of the agent's describer and lexicon."""

    def __init__(self, describer: Describer, verbs: Mapping[str, str],
                 tcns: Mapping[str, TaskConceptNetwork] | None = None,
                 kinds: frozenset[str] = frozenset()) -> None:
        self.describer = describer
        #: task word -> the English verb that says it (``go-to-location`` -> ``go``)
        self.verbs = verbs
        #: the tasks it knows (a learned task's word is its verb)
        self.tcns = tcns or {}
        #: the categories of things ("utensil"): ``utensil(x)`` reads "x is a utensil"
        self.kinds = kinds

    def verb(self, task: str) -> str:
        """A task (by handle, or by word) in English: a learned one as it was taught
        (``store``), an innate one by the verb that says it (``pick-up1`` -> pick up)."""
        word = task_word(task)
        tcn = self.tcns.get(task)
        if tcn is None and word == task:  # a word: is a task of that word learned?
            tcn = next((t for t in self.tcns.values() if t.word == word and not t.innate),
                       None)
        if tcn is not None and not tcn.innate:
            return word
        return self.verbs.get(word, word.replace("-", " "))

    def _said(self, task: str) -> bool:
        """Whether a task has words of its own: a verb of the lexicon, or a learned task."""
        tcn = self.tcns.get(task)
        return task_word(task) in self.verbs or (tcn is not None and not tcn.innate)

    def obstructed(self, blocker: str, target: str) -> str:
        return f"The open {self.describer.entity(blocker)} is in the way of " \
               f"{self.the(target)}."

    def searched_too_long(self, seconds: float, states: int) -> str:
        return f"I stopped looking for a plan after {seconds:.0f} seconds ({states} states " \
               "tried): that is my time limit, and this machine is slower than I expected."

    def could_not(self, problem: Problem) -> str:
        """``I couldn't go to the kitchen: the door is closed.``"""
        reason = self.reason(problem)
        doing = self.doing(problem.op)
        return f"I couldn't {doing}: {reason}." if reason else f"I couldn't {doing}."

    def not_seen(self, clause: Arg) -> str:
        """An end clause that never held: ``I did not see the stapler.``, ``I did not see the
        fridge open.``; a time of day not reached yet: ``I finished before 20:20.``"""
        if clause.role == UNTIL_TIME:
            return f"I finished before {clause.value}."
        what = self.the(clause.value)
        state = "" if clause.relation == StateWord.VISIBLE.value else f" {clause.relation}"
        return f"I did not see {what}{state}."

    def stuck(self, problem: Problem, task: Op) -> str:
        """Why it cannot go on with ``task``, then the question and what else one can say.
        A step with no words of its own (go-to-waypoint) is said as the task it is for."""
        if not self._said(problem.op.task):
            problem = problem.of(task)
        return f"{self.could_not(problem)} What do I do next for {task_word(task.task)}? " \
               f"{STOP_HINT}"

    def reason(self, problem: Problem) -> str | None:
        memory = self.describer.memory
        blocker = problem.blocker
        if blocker is not None and blocker in memory:
            if memory.has(StateWord.CLOSED.value, blocker) and memory.has("door", blocker):
                return f"{self.the(blocker)} is closed"
            return f"{self.the(blocker)} is in the way"
        if problem.failure is Failure.NO_PATH and not problem.obstructed and \
                problem.op.task.startswith("go-to"):
            return "there is no way there"
        return FAILURE_REASONS.get(problem.failure) if problem.failure is not None else None

    def doing(self, op: Op) -> str:
        """The task in words: ``go to the kitchen``, ``pick up the red apple``, ``drive 2
        meters``."""
        parts = [self.verb(op.task)]
        memory = self.describer.memory
        # the one asked comes first ("ask Bob the preferred drink")
        ordered = sorted(op.args, key=lambda a: 0 if a.role == "arg2" and not a.relation else 1)
        for arg in ordered:
            if arg.role in _CONTEXT_ROLES:
                continue
            if arg.value not in memory:  # a constant: "2 meters", "left", "for 3 minutes"
                said = {FOR: "for ", UNTIL_TIME: "until "}.get(arg.role, "")
                parts.append(f"{said}{arg.value}")
                continue
            if arg.relation:
                parts.append(_RELATION_WORDS.get(arg.relation, arg.relation))
            parts.append(self.the(arg.value))
        return " ".join(parts)

    def waiting_to_begin(self, begin: Op | None) -> str:
        """That the task begins when what it waits for is seen (a start clause, ch. 9.3)."""
        clause = begin.args[0] if begin is not None and begin.args else None
        if clause is None or clause.value not in self.describer.memory:
            return "I'll begin when it happens."
        return f"I'll begin when {self.the(clause.value)} is {clause.relation}."

    def keeping(self, op: Op) -> str:
        """That the goal being kept holds, and until when the agent keeps it (ch. 8.1.2)."""
        until, duration = op.arg("until"), op.arg(FOR)
        if until is not None and until.value in self.describer.memory:
            return f"I'll keep it so until {self.the(until.value)} is {until.relation}."
        if duration is not None:
            return f"I'll keep it so for {duration.value}."
        clock = op.arg(UNTIL_TIME)
        if clock is not None:
            return f"I'll keep it so until {clock.value}."
        return 'I\'ll keep it so until you say "You are done."'

    def the(self, handle: str) -> str:
        memory = self.describer.memory
        name = memory.name_of(handle)
        if name is not None:
            entity = memory.entity(handle)
            return name.capitalize() if entity.kind is EntityKind.PERSON else f"the {name}"
        return f"the {self.describer.entity(handle)}"


def english_verbs(verbs: Mapping[str, str], phrasal: Mapping[str, str]) -> dict[str, str]:
    """Task word -> the verb that says it: a phrasal verb first (``pick-up`` -> ``pick up``),
    else the first verb of the lexicon with that meaning (``go-to-location`` -> ``go``)."""
    out: dict[str, str] = {}
    for words, meaning in (*phrasal.items(), *verbs.items()):
        out.setdefault(meaning, words)
    return out
