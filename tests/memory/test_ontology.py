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


def test_the_agent_and_the_world_agree_on_what_things_afford() -> None:
    """What the ontology says a category affords (the agent plans with it) is what the world's
    catalogue simulates: no 'put it on the oven' planned that the world refuses."""
    from rosie_cli.world.catalogue import default_catalogue

    catalogue, ontology = default_catalogue(), default_ontology()
    for category in catalogue.categories():
        assert category in ontology, category
        info, affords = catalogue.info(category), set(ontology.affordances(category))
        simulated = {"surface": info.surface, "receptacle": info.receptacle,
                     "openable": info.openable, "grabbable": info.grabbable}
        for affordance, yes in simulated.items():
            assert yes == (affordance in affords), (category, affordance)
