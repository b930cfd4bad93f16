"""Scripts: the original Rosie test-script format, experimenter commands and !skip, and
running the same transcript in a world loaded from an original .info map."""

from __future__ import annotations

from rosie_cli.faces.script import LineKind, ScriptRunner, check, parse_script, read_script
from rosie_cli.session import Session, SessionConfig

from .conftest import TRANSCRIPTS, shared_maps


def test_parse_script() -> None:
    lines = parse_script("# a comment\n\n  Move the fork onto the table.  \n!place fork1 on "
                         "table1\n#another\n!skip\n")
    assert [(line.number, line.kind, line.text) for line in lines] == [
        (3, LineKind.UTTERANCE, "Move the fork onto the table."),
        (4, LineKind.EXPERIMENTER, "place fork1 on table1"),
        (6, LineKind.EXPERIMENTER, "skip"),
    ]


def test_experimenter_commands_change_the_world_and_errors_go_on(session: Session) -> None:
    runner = ScriptRunner(session)
    trace = runner.run(parse_script(
        "!place fork1 on table1\n!open fridge1\n!on lightswitch1\n!wait 30\n!set-time 10 15\n"
        "!teleport apple1 2 3 0\n!place fork1 on nothing1\n!fly\n"))
    facts = session.sim.facts()
    assert {"on(fork1,table1)", "open(fridge1)", "activated(lightswitch1)"} <= set(facts)
    assert session.sim.clock.time_of_day()[:2] == (10, 15)
    assert trace[:6] == ["! place fork1 on table1", "! open fridge1", "! on lightswitch1",
                         "! wait 30", "! set-time 10 15", "! teleport apple1 2 3 0"]
    assert trace[6].startswith("! place fork1 on nothing1: error: ")
    assert trace[7].startswith("! fly: error: ")


def test_skip_turns_the_agents_next_message_into_an_informational_line(
        session: Session) -> None:
    trace = ScriptRunner(session).run(parse_script("!skip\nMove the fork onto the table.\n"))
    assert trace == ['I: "Move the fork onto the table."', "> move1(gray fork, on1(table))",
                     '# skipped: R: "What is the next goal or subtask of move?"',
                     "# the script ended while the agent was waiting for an answer"]


def test_the_move_transcript_runs_the_same_in_the_original_kitchen_map() -> None:
    world = shared_maps() / "kitchen.info"
    session = Session(SessionConfig(world=str(world)))
    trace = ScriptRunner(session).run(read_script(TRANSCRIPTS / "move.script"))
    assert check(trace, TRANSCRIPTS / "move.trace") == []
    session.close()
