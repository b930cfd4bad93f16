"""Key bindings: Ctrl-C gives up the line (the session goes on): what was typed stays on the
screen, as in IPython and pgcli, and the next prompt starts on a clean line below; F2
toggles verbose output.

Ctrl-D on an empty line is prompt_toolkit's own: it ends the prompt with EOF, which quits.
"""

from __future__ import annotations

from prompt_toolkit.key_binding import KeyBindings, KeyPressEvent

from rosie_cli.faces.repl.state import ReplState


def make_key_bindings(state: ReplState) -> KeyBindings:
    bindings = KeyBindings()

    @bindings.add("c-c")
    def _give_up_line(event: KeyPressEvent) -> None:
        if event.app.current_buffer.text:
            event.app.exit(exception=KeyboardInterrupt, style="class:aborting")
        else:
            event.app.current_buffer.reset()

    @bindings.add("f2")
    def _toggle_verbose(event: KeyPressEvent) -> None:
        state.verbose = not state.verbose
        event.app.invalidate()

    return bindings
