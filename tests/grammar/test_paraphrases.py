"""Everyday wording: every paraphrase in paraphrases.toml does what the set says it does.

``same``: its preferred reading is the canonical line's message (``text`` fields aside);
``grounded``: a fresh session starts the very task the canonical line starts; ``asks``: the
agent asks which is meant (a clarification question) instead of guessing.
"""

from __future__ import annotations

import pytest

from .paraphrase_set import Expect, Paraphrase, first_response, holds, load, reading

SET = load()


def test_the_set_covers_every_kind_of_line() -> None:
    kinds = {p.kind for p in SET}
    assert {"manipulation", "navigation", "steering", "perception", "find", "communication",
            "remember", "recall", "wait", "until", "goal", "conditional", "statement",
            "answer", "yes-no", "done", "sequence", "learned-task"} <= kinds
    assert sum(p.expect is Expect.SAME for p in SET) > 200


@pytest.mark.parametrize("p", [p for p in SET if p.expect is Expect.SAME], ids=lambda p: p.text)
def test_a_paraphrase_reads_as_the_canonical_line(p: Paraphrase) -> None:
    canonical = reading(p.world, p.canonical)
    assert canonical is not None, f"the canonical line does not read: {p.canonical}"
    assert reading(p.world, p.text) == canonical


@pytest.mark.parametrize("p", [p for p in SET if p.expect is not Expect.SAME],
                         ids=lambda p: p.id)
def test_a_paraphrase_grounds_as_the_canonical_line_or_asks(p: Paraphrase) -> None:
    assert holds(p), first_response(p.world, p.text)
