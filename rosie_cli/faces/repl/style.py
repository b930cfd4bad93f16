"""The prompt_toolkit Style of the prompt, the bottom toolbar, the completion menu and the
input line's words. The words' colours are the semantic theme's (``faces/render.py``:
``THEME``), translated, so the input line and the printed output agree."""

from __future__ import annotations

from prompt_toolkit.styles import Style
from prompt_toolkit.styles.base import ANSI_COLOR_NAMES
from rich.color import Color, ColorType
from rich.style import Style as RichStyle

from rosie_cli.faces.render import THEME, StyleName
from rosie_cli.grammar.words import WordKind

PROMPT = "class:prompt"
PROMPT_WAITING = "class:prompt.waiting"
#: the theme's style of each kind of word
WORD_STYLES = {
    WordKind.VERB: StyleName.WORD_VERB, WordKind.NOUN: StyleName.WORD_NOUN,
    WordKind.ADJECTIVE: StyleName.WORD_ADJECTIVE, WordKind.NAME: StyleName.WORD_NAME,
    WordKind.RELATION: StyleName.WORD_RELATION, WordKind.NUMBER: StyleName.WORD_NUMBER,
    WordKind.CLOSED: StyleName.WORD_CLOSED, WordKind.QUOTE: StyleName.WORD_QUOTE,
    WordKind.UNKNOWN: StyleName.WORD_UNKNOWN,
}


def word_class(kind: WordKind, meta: bool = False) -> str:
    """The prompt_toolkit class of a word of this kind (or of a meta-command line)."""
    return f"class:{StyleName.WORD_META if meta else WORD_STYLES[kind]}"


def _colour(color: Color | None) -> str:
    if color is None or color.type is ColorType.DEFAULT:
        return ""
    if color.type is ColorType.STANDARD and color.number is not None:
        return ANSI_COLOR_NAMES[1 + color.number]  # the first is "ansidefault"
    return color.get_truecolor().hex


def prompt_toolkit_style(style: RichStyle) -> str:
    """A rich style (``bold red underline``) as prompt_toolkit writes it."""
    parts = [name for name, on in (("bold", style.bold), ("italic", style.italic),
                                   ("underline", style.underline)) if on]
    parts += [c for c in (_colour(style.color),) if c]
    background = _colour(style.bgcolor)
    if background:
        parts.append(f"bg:{background}")
    return " ".join(parts)


def make_style() -> Style:
    words = {str(name): prompt_toolkit_style(THEME.styles[name])
             for name in (*WORD_STYLES.values(), StyleName.WORD_META)}
    return Style.from_dict({
        "prompt": "ansicyan bold",
        "prompt.waiting": "ansiyellow bold",
        "bottom-toolbar": "noreverse bg:#303030 #d0d0d0",
        "bottom-toolbar.key": "bold #ffffff",
        "bottom-toolbar.waiting": "bold ansiyellow",
        "bottom-toolbar.idle": "#a0a0a0",
        "completion-menu.completion": "bg:#303030 #d0d0d0",
        "completion-menu.completion.current": "bg:ansicyan #000000",
        **words,
    })
