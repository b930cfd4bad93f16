"""The interactive REPL face: a person teaches the agent by typing (prompt_toolkit + rich).

Split by concern: ``app`` (the loop), ``state`` (what the loop keeps), ``meta`` (the
``:commands``), ``completer``, ``keys``, ``toolbar`` and ``style``.
"""

from rosie_cli.faces.repl.app import run_repl

__all__ = ["run_repl"]
