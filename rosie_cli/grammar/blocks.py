"""The block constructions of the grammar (beyond the dissertation, 9.7, Fig. 9.12): a branch
of several steps that rejoins. "If the fridge is closed, then do the following tasks." ...
"Otherwise." (``Otherwise, do the following tasks.``, ``Otherwise, if ..., then do the
following tasks.``) ... "End of if.". A base of the message builder (grammar/transformer.py):
one method per rule."""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer, v_args
from lark.tree import Meta

from rosie_cli.grammar.messages import BlockEnd, BlockStart, GoalPredicate, ListStart, Otherwise

#: the verb that makes "If ..., then complete the following tasks." a to-do list
COMPLETE = "complete"


@v_args(meta=True)
class BlockBuilder(Transformer[Token, Any]):
    sentence: str

    def block_start(self, meta: Meta, children: list[Any]) -> BlockStart | ListStart:
        """``If C, then do the following tasks.``: a block; ``If C, then complete the
        following tasks.`` (the dissertation's words, Fig. 10.8): a to-do list on a branch, its
        tasks done in any order."""
        conditions = tuple(c for c in children if isinstance(c, GoalPredicate))
        kind = next(str(c) for c in children if isinstance(c, Token) and c.type == "LIST_START")
        if kind.lower().startswith(COMPLETE):
            return ListStart(conditions, text=self.sentence)
        return BlockStart(conditions, text=self.sentence)

    def otherwise_block(self, meta: Meta, children: list[Any]) -> Otherwise:
        """``Otherwise.``: the else branch of the block being taught."""
        return Otherwise(BlockStart(text=self.sentence), text=self.sentence)

    def block_end(self, meta: Meta, children: list[Any]) -> BlockEnd:
        return BlockEnd(text=self.sentence)
