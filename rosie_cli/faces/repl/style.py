"""The prompt_toolkit Style of the prompt, the bottom toolbar and the completion menu."""

from __future__ import annotations

from prompt_toolkit.styles import Style

PROMPT = "class:prompt"
PROMPT_WAITING = "class:prompt.waiting"


def make_style() -> Style:
    return Style.from_dict({
        "prompt": "ansicyan bold",
        "prompt.waiting": "ansiyellow bold",
        "bottom-toolbar": "noreverse bg:#303030 #d0d0d0",
        "bottom-toolbar.key": "bold #ffffff",
        "bottom-toolbar.waiting": "bold ansiyellow",
        "bottom-toolbar.idle": "#a0a0a0",
        "completion-menu.completion": "bg:#303030 #d0d0d0",
        "completion-menu.completion.current": "bg:ansicyan #000000",
    })
