"""Understanding the predicates of Rosie map lines (``grabbable``, ``color=red1``...).

What is understood is kept; anything else is ignored without failing.
"""

from __future__ import annotations

from dataclasses import dataclass

from rosie_cli.world.spec import ObjectState, concept_word

SHAPES = frozenset({"cylinder", "sphere", "cone", "cube", "box"})
_STATE_WORDS = {
    "open": ObjectState.OPEN,
    "opened": ObjectState.OPEN,
    "closed": ObjectState.CLOSED,
    "on": ObjectState.ACTIVATED,
    "activated": ObjectState.ACTIVATED,
    "off": ObjectState.NOT_ACTIVATED,
    "not-activated": ObjectState.NOT_ACTIVATED,
}
_IGNORED = frozenset({"custom-model", "openbox"})
_RAW_VALUE_KEYS = frozenset({"temp_id"})


@dataclass
class PredicateSummary:
    """What a list of predicates says about an object."""

    category: str | None = None
    color: str | None = None
    shape: str | None = None
    name: str | None = None
    name_handle: str | None = None
    modifiers: tuple[str, ...] = ()
    grabbable: bool | None = None
    state: ObjectState | None = None
    properties: tuple[tuple[str, str], ...] = ()


def summarize(predicates: tuple[str, ...]) -> PredicateSummary:
    summary = PredicateSummary()
    for predicate in predicates:
        lowered = predicate.lower()
        if "=" in lowered:
            key, _, value = lowered.partition("=")
            _key_value(summary, concept_word(key), value)
        else:
            _flag(summary, lowered)
    return summary


def _flag(summary: PredicateSummary, word: str) -> None:
    base = concept_word(word)
    if word in _IGNORED or base in _IGNORED:
        return
    if base == "grabbable":
        summary.grabbable = True
    elif base == "not-grabbable":
        summary.grabbable = False
    elif base in SHAPES:
        summary.shape = base
    elif base in _STATE_WORDS:
        summary.state = _STATE_WORDS[base]
    elif base == "dispenser":
        summary.properties += (("dispenser", "true"),)


def _key_value(summary: PredicateSummary, key: str, raw: str) -> None:
    value = raw if key in _RAW_VALUE_KEYS else concept_word(raw)
    if not value:
        return
    if key == "color":
        summary.color = value
    elif key == "shape":
        summary.shape = value
    elif key == "name":
        summary.name = value
        summary.name_handle = raw
    elif key == "modifier":
        summary.modifiers += (value,)
    elif key == "category":
        summary.category = value
    elif key in ("door", "state") and value in _STATE_WORDS:
        summary.state = _STATE_WORDS[value]
    elif key == "grabbable":
        summary.grabbable = value not in ("false", "no", "not-grabbable")
    else:
        summary.properties += ((key, value),)
