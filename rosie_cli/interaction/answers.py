"""Answers to the instructor's questions: what the agent learned and why it acts (D7, which
the dissertation leaves out of its scope and says its declarative goal graphs make possible).

Every answer is read off what the agent holds: a task's goal graph (``goal_words.py``), the
decisions it made (``tasks/execution/decisions.py``: the task and goal each subtask was for,
how it was chosen, the rule that chose it and the instruction that rule was learned in), the
task stack, working memory and episodic memory. A question changes nothing, and a question
the agent was waiting on stays open.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.events import AgentSaid
from rosie_cli.grammar.asking import Asked, Question
from rosie_cli.grammar.lexicon import WordClass, gerund
from rosie_cli.grammar.phrases import Command, Determiner, NounPhrase
from rosie_cli.interaction.goal_words import graph_words, sentences
from rosie_cli.interaction.pupil import Knowing
from rosie_cli.interaction.templates import READY, task_word
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.working import EntityKind
from rosie_cli.tasks.execution.decide import How
from rosie_cli.tasks.execution.decisions import Decision
from rosie_cli.tasks.innate import is_primitive
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.tcn import TaskConceptNetwork

Commit = Callable[[], None]
#: how many things one answer about "the fork" speaks of, when several fit
MOST_THINGS = 3
_SUPPORT = ("on", "in")
#: states that say how it is perceived, not how it is (said apart, when it was seen)
_PERCEIVED = frozenset({"visible", "reachable", "confirmed"})


class Answers:
    def __init__(self, agent: Knowing) -> None:
        self.agent = agent

    def interpret(self, question: Question) -> Commit:
        text = self.answer(question)
        return lambda: self.agent.events.emit(AgentSaid(text))

    def answer(self, question: Question) -> str:
        answer = {Asked.GOAL: self._goal, Asked.STEPS: self._goal, Asked.HOW: self._goal,
                  Asked.WHY: self._why, Asked.WHY_NOW: self._why_now,
                  Asked.DOING: self._doing, Asked.ABOUT: self._about,
                  Asked.WHERE: self._where}[question.asked]
        return answer(question)

    # ---- what was learned -------------------------------------------------------------
    def _goal(self, question: Question) -> str:
        """The goal graph in words; for "How do you store a soda?", about the soda."""
        tcn = self._tcn(question.verb)
        english = self.agent.words.verb(question.verb) if tcn is not None else \
            task_word(question.verb)
        if tcn is None:
            return f"I don't know how to {english} yet: ask me to do it, and I will ask " \
                   "you what its goal is."
        things = _things(tcn, question.command) if question.command is not None else {}
        graph = graph_words(tcn, things, self.agent.words)
        said = sentences(graph.clauses(), graph.opening())
        if not said:
            return f"I know how to {english} without being taught." if tcn.innate else \
                f"I know {english}, but I was not taught its goal or steps yet."
        if question.asked is Asked.STEPS and not tcn.subtasks():
            said += " I was not taught its steps: I find them by planning."
        return said + (" I know this without being taught." if tcn.innate else "")

    # ---- why it acted -----------------------------------------------------------------
    def _why(self, question: Question) -> str:
        command = question.command
        assert command is not None
        found = next((d for d in self.agent.decisions.latest()
                      if task_word(d.op.task) == command.verb and not is_primitive(d.op.task)
                      and self._fits(command, d.op)), None)
        if found is None:
            return f"I did not {_asked(question.text)}."
        return self.why(found)

    def why(self, decision: Decision) -> str:
        """``I chose to open the fridge to store the blue soda: the goal was that ... A rule I
        learned chose it ...``"""
        words = self.agent.words
        said = f"I chose to {words.doing(decision.op)} to {words.doing(decision.task)}"
        goal = [self._fact(f) for f in decision.desired if f.name != EXECUTED]
        if goal:
            said += f": the goal was that {' and '.join(goal)}"
        return f"{said}. {self._how(decision)}."

    def last_decision(self) -> str:
        """What ``:why`` says: why the last subtask was chosen."""
        last = next((d for d in self.agent.decisions.latest() if not is_primitive(d.op.task)),
                    None)
        return self.why(last) if last is not None else "I have not decided anything yet."

    def _how(self, decision: Decision) -> str:
        plan = len(decision.plan)
        if decision.how is How.POLICY:
            said = self.agent.learned_in.get(decision.rule or "")
            when = f'after you said "{said.rstrip(".!")}"' if said else "before this session"
            return "A rule I learned chose it: I learned it by explaining how that step " \
                   f"helped reach the goal, {when}"
        if decision.how is How.SEARCH:
            return f"I found it by planning: it was the first of {plan + 1} steps that " \
                   "reach the goal"
        if decision.how is How.PLAN:
            return f"It was the next step of the plan I found ({plan} more after it)" if plan \
                else "It was the last step of the plan I found"
        if decision.how is How.INSTRUCTED:
            return "You told me to"
        if decision.how is How.STEP:
            return f"It is a step of {task_word(decision.task.task)} that you taught me"
        return "I know to do that without being taught"

    def _why_now(self, question: Question) -> str:
        segments = [s for s in self.agent.stack if task_word(s.task) == question.verb and
                    all(self._fits_any(np, s.op) for np in question.about)]
        if not segments:
            doing = self._doing(question)
            return f"I am not {_asked(question.text, 3)} now. {doing}"
        segment = segments[-1]
        said = self._chain(segment.op, segment.outer)
        decision = next((d for d in self.agent.decisions.latest() if d.op == segment.op), None)
        if decision is not None:
            return f"{said}. {self._how(decision)}."
        return f"{said}: you asked me to." if not segment.outer else f"{said}."

    def _doing(self, question: Question | None = None) -> str:
        stack = list(self.agent.stack)
        if not stack:
            return f"Nothing: {READY}"
        top = stack[-1]
        said = self._chain(top.op, top.outer)
        if self.agent.waiting_for_instructor():
            said += ", and I am waiting for you to answer my question"
        return said + "."

    def _chain(self, op: Op, outer: tuple[Op, ...]) -> str:
        """``I am going to the kitchen to fetch the mug, to serve Mary``."""
        words = self.agent.words
        said = f"I am {_ing(words.doing(op))}"
        for parent in reversed(outer):
            said += f" to {words.doing(parent)}" if parent is outer[-1] else \
                f", to {words.doing(parent)}"
        return said

    # ---- what it believes -------------------------------------------------------------
    def _where(self, question: Question) -> str:
        return " ".join(self._about_each(np, where=True) for np in question.about)

    def _about(self, question: Question) -> str:
        return " ".join(self._about_each(np, where=False) for np in question.about)

    def _about_each(self, np: NounPhrase, where: bool) -> str:
        found = self._fitting(np)[:MOST_THINGS]
        if not found:
            return self._remembered(np)
        return " ".join(self._thing(h, where) for h in found)

    def _thing(self, handle: str, where: bool) -> str:
        """Where: ``The blue soda is in the fridge in the kitchen: I last saw it 2 seconds
        ago.``; about: what it is, its states, when it was seen."""
        seen = self._seen(handle)
        if where:
            support = self._support(handle)
            the = self.agent.words.the(handle)
            place = f"{the} is {support}" if support else f"I don't know where {the} is"
            return f"{place[:1].upper()}{place[1:]}: {seen}."
        said = self.agent.describer.sentence(handle)
        states = sorted(self.agent.memory.properties(handle) & self._states())
        if states:
            said += f" It is {' and '.join(states)}."
        return f"{said} {seen[:1].upper()}{seen[1:]}."

    def _support(self, handle: str) -> str:
        """``on the table in the kitchen``: what it rests on or in, then the room."""
        memory = self.agent.memory
        facts = [f for f in memory.relations_of(handle) if f.args[0] == handle and
                 f.name in _SUPPORT and f.args[1] in memory]
        facts.sort(key=lambda f: memory.entity(f.args[1]).kind is EntityKind.LOCATION)
        return " ".join(f"{f.name} {self._the(f.args[1])}" for f in facts[:2])

    def _seen(self, handle: str) -> str:
        memory = self.agent.memory
        if memory.has("visible", handle):
            return "I can see it now"
        moment = self.agent.episodic.last_when(handle, "visible")
        if moment is None:
            return "I have not seen it myself"
        return f"I last saw it {_ago(self.agent.now_s() - moment.time_s)}"

    def _remembered(self, np: NounPhrase) -> str:
        words = tuple(dict.fromkeys((*np.adjectives, *((np.head,) if np.head else ()))))
        found = self.agent.episodic.remembered(words, np.name, set())
        if found is None:
            return f"I know nothing about {_said(np)}."
        snapshot, _ = found
        room = self._the(snapshot.waypoint) if snapshot.waypoint in self.agent.memory else \
            "another room"
        return f"I last saw {_said(np)} in {room}, " \
               f"{_ago(self.agent.now_s() - snapshot.time_s)}."

    # ---- helpers ----------------------------------------------------------------------
    def _tcn(self, verb: str) -> TaskConceptNetwork | None:
        tcns = sorted(self.agent.tcns.values(), key=lambda t: (t.innate, t.handle))
        return next((t for t in tcns if t.word == verb or task_word(t.handle) == verb), None)

    def _states(self) -> frozenset[str]:
        classes = self.agent.lexicon.classes
        return (frozenset(classes[WordClass.STATE].values()) |
                frozenset(classes[WordClass.SWITCH_STATE].values())) - _PERCEIVED

    def _the(self, handle: str) -> str:
        return self.agent.words.the(handle)

    def _fact(self, fact: Fact) -> str:
        args = [self._the(a) if a in self.agent.memory else a for a in fact.args]
        if len(args) == 2:
            return f"{args[0]} is {fact.name.replace('-', ' ')} {args[1]}"
        return f"{args[0]} is {fact.name}" if args else fact.name

    def _fitting(self, np: NounPhrase) -> list[str]:
        """The believed things the phrase fits (no choice made, nothing created)."""
        return [e.handle for e in self.agent.memory.entities() if self._fits_np(np, e.handle)]

    def _fits_np(self, np: NounPhrase, handle: str) -> bool:
        memory = self.agent.memory
        if np.determiner is Determiner.IT:
            return False
        if np.name is not None:
            return memory.name_of(handle) == np.name or memory.has("name", handle) and \
                any(f.args[1:] == (np.name,) for f in memory.named_first("name", handle))
        words = [*np.adjectives, *((np.head,) if np.head else ())]
        return bool(words) and all(memory.has(w, handle) for w in words)

    def _fits_any(self, np: NounPhrase, op: Op) -> bool:
        return any(self._fits_np(np, a.value) for a in op.args if a.value in self.agent.memory)

    def _fits(self, command: Command, op: Op) -> bool:
        phrases = [p for p in (command.object, command.recipient,
                               command.destination.target if command.destination else None)
                   if p is not None]
        return all(self._fits_any(np, op) for np in phrases)


def _things(tcn: TaskConceptNetwork, command: Command) -> dict[str, str]:
    """The slots a question's command names: "How do you store a soda?" -> $1: the soda."""
    slots = tcn.role_slots()
    out: dict[str, str] = {}
    if command.object is not None and ("arg1", "value") in slots:
        out[slots[("arg1", "value")]] = _said(command.object)
    if command.destination is not None:
        if ("arg2", "relation") in slots:
            out[slots[("arg2", "relation")]] = command.destination.relation
        if ("arg2", "value") in slots:
            out[slots[("arg2", "value")]] = _said(command.destination.target)
    return out


def _said(np: NounPhrase) -> str:
    """A phrase as the agent says it back: ``a soda`` -> the soda, ``Mary``."""
    if np.name is not None:
        return np.name.capitalize()
    words = [*np.adjectives, *((np.head,) if np.head else ())]
    return "the " + " ".join(words) if words else np.text or "it"


def _asked(text: str, skip: int = 3) -> str:
    """The question's words after its opening: "Why did you open the fridge?" -> open the
    fridge."""
    parts = text.strip().rstrip("?.!").split(maxsplit=skip)
    return parts[skip] if len(parts) > skip else ""


def _ing(doing: str) -> str:
    """``go to the kitchen`` -> going to the kitchen."""
    first, _, rest = doing.partition(" ")
    return f"{gerund(first)} {rest}".strip()


def _ago(seconds: float) -> str:
    seconds = max(0.0, seconds)
    if seconds < 2:
        return "just now"
    if seconds < 120:
        return f"{seconds:.0f} seconds ago"
    return f"{seconds / 60:.0f} minutes ago"
