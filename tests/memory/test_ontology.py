"""The ontology: supercategories and inherited affordances (ch. 5.1); a bad file is an error."""

from __future__ import annotations

import pytest

from rosie_cli.errors import FileProblem
from rosie_cli.memory.ontology import Ontology, default_ontology


def test_lineage_and_inherited_affordances() -> None:
    ontology = default_ontology()
    assert ontology.lineage("fork") == ("fork", "utensil", "kitchenware", "object", "entity")
    assert "grabbable" in ontology.affordances("fork")
    assert set(ontology.affordances("fridge")) >= {"receptacle", "openable"}
    assert set(ontology.affordances("garbage")) >= {"receptacle", "always-open"}
    assert "surface" in ontology.affordances("table")
    assert ontology.is_a("chef", "person")


def test_most_specific() -> None:
    ontology = default_ontology()
    assert ontology.most_specific({"object", "kitchenware", "mug", "entity"}) == "mug"
    assert ontology.most_specific({"gray", "closed"}) is None


def test_unknown_supercategory_is_reported_with_its_line() -> None:
    with pytest.raises(FileProblem) as caught:
        Ontology.from_text("entity1 entity none1\n  fork1 fork utensil1\n", "o.txt")
    assert caught.value.line == 2 and "utensil1" in caught.value.message
