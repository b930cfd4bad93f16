"""The house rule of interaction/: it takes the agent as a ``Pupil`` (interaction/pupil.py),
and never imports the agent's module, not even for type checking."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

from rosie_cli.session import Session

INTERACTION = Path(__file__).resolve().parents[2] / "rosie_cli" / "interaction"
AGENT = "rosie_cli.agent"


def _modules() -> list[Path]:
    found = sorted(INTERACTION.rglob("*.py"))
    assert len(found) > 20  # the folder was found
    return found


def _imported(source: str, package: tuple[str, ...] = ("rosie_cli", "interaction")) -> set[str]:
    """Every module a file of ``package`` imports, anywhere in it (under ``if TYPE_CHECKING:``,
    in a function), relative imports made absolute, ``from X import y`` counted as ``X.y``."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                within = package[:len(package) - node.level + 1]
                base = ".".join(within + ((base,) if base else ()))
            out.add(base)
            out.update(f"{base}.{alias.name}" for alias in node.names)
    return out


def _imports_agent(source: str) -> list[str]:
    return sorted(m for m in _imported(source) if m == AGENT or m.startswith(AGENT + "."))


def _agent_uses(tree: ast.AST) -> set[str]:
    """The members read or written through ``agent.X``, ``self.agent.X``, ``g.agent.X``."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            owner = node.value
            if isinstance(owner, ast.Name) and owner.id == "agent" or \
                    isinstance(owner, ast.Attribute) and owner.attr == "agent":
                out.add(node.attr)
    return out


def _members(name: str) -> set[str]:
    """The members a protocol of pupil.py declares itself (not those of its bases)."""
    tree = ast.parse((INTERACTION / "pupil.py").read_text())
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == name)
    out: set[str] = set()
    for node in cls.body:
        if isinstance(node, ast.FunctionDef):
            out.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out.add(node.target.id)
    return out


def test_interaction_never_imports_the_agent() -> None:
    found = {path.name: _imports_agent(path.read_text()) for path in _modules()}
    assert {name: agent for name, agent in found.items() if agent} == {}


def test_the_check_sees_every_kind_of_import() -> None:
    assert _imports_agent("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                          "    from rosie_cli.agent import Agent\n")
    assert _imports_agent("def f() -> None:\n    import rosie_cli.agent\n")
    assert _imports_agent("from rosie_cli import agent\n")
    assert _imports_agent("from .. import agent\n")
    assert _imports_agent("from ..agent import Checkpoint\n")
    assert not _imports_agent("from rosie_cli.agents import Agent\n"
                              "from rosie_cli.interaction.pupil import Pupil\n")


def test_the_protocols_name_exactly_what_interaction_uses() -> None:
    used: set[str] = set()
    for path in _modules():
        if path.name != "pupil.py":
            used |= _agent_uses(ast.parse(path.read_text()))
    knowing, pupil = _members("Knowing"), _members("Pupil")
    assert not knowing & pupil
    assert knowing | pupil == used
    # Knowing is what answering reads, and no more
    assert knowing == _agent_uses(ast.parse((INTERACTION / "answers.py").read_text()))


def test_an_agent_has_every_member(session: Session) -> None:
    """mypy checks the types (``_a_pupil`` in agent.py); here, that each member is there at
    run time (looked up statically, so the parser is not built)."""
    for name in sorted(_members("Knowing") | _members("Pupil")):
        inspect.getattr_static(session.agent, name)
