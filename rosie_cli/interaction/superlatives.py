"""Superlative requests in commands (ch. 5.4.1): "Find the heaviest block.", "Put the coldest
block on the goal."

"The heaviest block" names no entity yet: which block it is, the agent finds out by measuring.
So a command whose object is a superlative becomes the innate find-superlative task, with the
category, the property and its extreme as arguments, and the destination said (the goal region
when none is). Other verbs cannot take one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rosie_cli.errors import InputError
from rosie_cli.grammar.messages import Command
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.innate.superlatives import superlative_op

if TYPE_CHECKING:
    from rosie_cli.interaction.grounding import Bound, Grounder

#: the verbs a superlative object can go with
VERBS = frozenset({"find", "put-down", "move", "fetch"})


def superlative_task(g: Grounder, command: Command, bound: Bound) -> Op:
    np = command.object
    assert np is not None and np.superlative is not None
    meaning = g.agent.lexicon.superlatives.get(np.superlative)
    if meaning is None or command.verb not in VERBS or np.head is None:
        raise InputError(f'I can find {np.describe()} or put it somewhere, but not '
                         f'"{command.verb}" it.',
                         hint=f'Say "Find {np.describe()}." or "Put {np.describe()} on '
                              'the goal."', text=command.text)
    prop, extreme = meaning
    destination = None
    if command.destination is not None:
        destination = bound.ref(g.resolve(command.destination.target))
    return superlative_op(np.head, prop, extreme, destination)
