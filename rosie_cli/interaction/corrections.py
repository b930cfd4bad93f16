"""Correcting what the agent learned: ``Forget move.`` and ``Undo.``.

``Forget move.`` names the learned task and how many rules were learned from it, and asks
before it forgets them (a task another one uses as a step, one being done now, or an innate one
is refused, saying why). ``Undo.`` puts back exactly what the agent knew before the last
instruction that taught it something (tasks, rules, long-term edges, verbs): a knowledge dump
before that instruction and after the undo are the same. A task going on stops.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import Forget, Message, Undo
from rosie_cli.interaction import templates
from rosie_cli.interaction.clarify import Clarifier, Doubt, Unclear
from rosie_cli.interaction.discourse import Segment
from rosie_cli.interaction.pupil import Checkpoint, Pupil
from rosie_cli.tasks.innate import BY_WORD
from rosie_cli.tasks.tcn import TaskConceptNetwork
from rosie_cli.tasks.untaught import rules_about, taught_tasks, untaught

Commit = Callable[[], None]
EXAMPLES = ("Forget move.", "Undo.")


class Corrections:
    def __init__(self, agent: Pupil, clarifier: Clarifier) -> None:
        self.agent = agent
        self.clarifier = clarifier

    @staticmethod
    def takes(message: Message) -> bool:
        return isinstance(message, Forget | Undo)

    def interpret(self, message: Message, waiting: Segment | None) -> Commit:
        if isinstance(message, Undo):
            return self._undo(message)
        assert isinstance(message, Forget)
        handle = self._forgettable(message)
        if not message.confirmed:
            rules = len(self.agent.rules_about(handle))
            question = templates.forget_question(message.verb, rules)
            return self.clarifier.ask(Unclear(Doubt.CONFIRM, question), message, waiting)

        def forget() -> None:
            rules = len(self.agent.rules_about(handle))
            self.agent.forget_tasks([handle])
            self.agent.events.emit(AgentSaid(templates.forgot(message.verb, rules)))
        return forget

    def _forgettable(self, message: Forget) -> str:
        """The handle of the learned task the verb names, if it can be forgotten now."""
        word, agent = message.verb, self.agent
        if word in BY_WORD:
            raise DialogueError(f"I can't forget {word}: I know how to do it without being "
                                "taught.", text=message.text, examples=EXAMPLES)
        handle = next((h for h, t in agent.tcns.items() if t.word == word and not t.innate),
                      None)
        if handle is None:
            raise DialogueError(f"I don't know a task {word}: there is nothing to forget.",
                                text=message.text, examples=EXAMPLES)
        if any(segment.task == handle for segment in agent.executor.stack):
            raise DialogueError(f"I am doing {word} now; say \"Stop.\" first, then forget it.",
                                text=message.text, examples=("Stop.",))
        users = sorted(t.word for t in agent.tcns.values() if t.handle != handle
                       and any(op.task == handle for _, op in t.subtasks()))
        if users:
            raise DialogueError(f"{' and '.join(users).capitalize()} uses {word} as a step: "
                                f"forget {users[0]} first.", text=message.text,
                                examples=(f"Forget {users[0]}.",))
        return handle

    def _undo(self, message: Undo) -> Commit:
        agent = self.agent
        if not agent.taught:
            raise DialogueError("I have learned nothing to undo.", text=message.text,
                                examples=("Move the fork onto the table.",))
        _, checkpoint = agent.taught[-1]
        busy = len(agent.executor.stack) > 0
        what = changes(checkpoint, agent.checkpoint())

        def undo() -> None:
            agent.taught.pop()
            agent.restore(checkpoint)
            # no task is going on now: one begun with nothing taught is not kept
            agent.forget_tasks(untaught(list(agent.tcns), agent.tcns, agent.rules))
            agent.undid = True
            agent.events.emit(AgentSaid(templates.undone(what, stopped=busy)))
        return undo


def changes(before: Checkpoint, now: Checkpoint) -> str:
    """What going back to ``before`` changes, in words: "store is known again (8 rules)"."""
    old, new = taught_tasks(before.tcns), taught_tasks(now.tcns)
    count = templates.rule_count
    parts = [f"{old[h].word} is known again ({count(len(rules_about(before.rules, h)))})"
             for h in sorted(old.keys() - new.keys())]
    parts += [f"I no longer know {new[h].word}" for h in sorted(new.keys() - old.keys())]
    parts += [f"{old[h].word} is as it was" for h in sorted(old.keys() & new.keys())
              if old[h].graph is not new[h].graph
              and repr(old[h].to_data()) != repr(new[h].to_data())]
    delta = len(now.rules.learned()) - len(before.rules.learned())
    if delta and not parts:
        parts.append(f"{count(abs(delta))} {'forgotten' if delta > 0 else 'known again'}")
    return "; ".join(parts) or "what I knew is as it was"


#: how many instructions back ``Undo.`` can go
UNDO_DEPTH = 50


def _changed_besides_rules(before: Checkpoint, agent: Pupil) -> bool:
    """Whether the verbs, long-term edges or taught tasks differ from ``before`` (the tasks'
    graphs compared node by node and edge by edge, cheaper than writing them out)."""
    if before.verbs != agent.verbs or before.edges != agent.edges.snapshot():
        return True
    old, new = taught_tasks(before.tcns), taught_tasks(agent.tcns)
    return old.keys() != new.keys() or any(not _same(old[h], new[h]) for h in old)


def _same(a: TaskConceptNetwork, b: TaskConceptNetwork) -> bool:
    ga, gb = a.graph, b.graph
    if ga is gb:  # shared since the checkpoint: not written (tasks/tcn_writes.py)
        return True
    return dict(ga.nodes(data=True)) == dict(gb.nodes(data=True)) and \
        {(u, v): d for u, v, d in ga.edges(data=True)} == \
        {(u, v): d for u, v, d in gb.edges(data=True)}


def remember_turn(agent: Pupil, said: str, before: Checkpoint) -> None:
    """After an instruction: if it taught something, keep what was known before it (for
    ``Undo.``; an undo itself is not kept) and the instruction each new rule was learned in."""
    if agent.undid:
        agent.undid = False
        return
    old = frozenset(r.name for r in before.rules.learned())
    now = [r.name for r in agent.rules.learned()]
    if frozenset(now) == old and not _changed_besides_rules(before, agent):
        return
    agent.taught.append((said, before))
    del agent.taught[:-UNDO_DEPTH]
    for name in now:
        if name not in old:
            agent.learned_in.setdefault(name, said)
