"""Parse time of the hardest sentences under the length limit (issue: bounded parsing).

Families of sentences that make an Earley parse work hard, each grown phrase by phrase up to
the parser's character limit: prepositional chains whose readings grow like the Catalan
numbers, long conjunctions of goal predicates, stacked modifiers, long quoted messages, and a
chain one phrase past the limit (refused at once). Prints, per family, the longest sentence,
its readings and the slowest parse (minimum of repeats), then the slowest overall.

    python bench/parse.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

from rosie_cli.errors import InputError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.parser import MAX_CHARACTERS, SentenceParser

FAMILIES: dict[str, tuple[str, str, str]] = {  # start, repeated phrase, end
    "ambiguous chain": ("Move the fork", " on the fork of the fork", " on the table."),
    "destination chain": ("Move the fork", " on the table", "."),
    "goal conjunction": ("The goal is that the soda is in the fridge",
                         " and the fork is on the table", "."),
    "modifiers": ("Pick up the", " red", " mug."),
    "quoted message": ('Say "', "hello there ", '".'),
    "noun-phrase restrictions": ("Pick up the fork", " on the table in the kitchen", "."),
}


def grown(start: str, phrase: str, end: str, limit: int) -> list[str]:
    out, middle = [], ""
    while len(start + middle + phrase + end) <= limit:
        middle += phrase
        out.append(start + middle + end)
    return out


def timed(parser: SentenceParser, sentence: str, repeats: int) -> tuple[float, int | str]:
    best, outcome = float("inf"), ""
    for _ in range(repeats):
        began = time.perf_counter()
        try:
            outcome = len(parser.readings(sentence))
        except InputError as error:
            outcome = type(error).__name__
        best = min(best, time.perf_counter() - began)
    return best, outcome


def main() -> None:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--repeats", type=int, default=3)
    args = options.parse_args()
    parser = SentenceParser(Lexicon.load())
    print(f"limit {MAX_CHARACTERS} characters")
    slowest = (0.0, "")
    for name, (start, phrase, end) in FAMILIES.items():
        sentences = grown(start, phrase, end, MAX_CHARACTERS)
        worst = max((timed(parser, s, args.repeats), s) for s in sentences)
        (seconds, outcome), sentence = worst
        print(f"{name:24} {len(sentences):3} sentences  slowest {seconds * 1000:7.1f} ms "
              f"({len(sentence)} chars, {outcome} readings)")
        slowest = max(slowest, (seconds, sentence))
    over = grown(*FAMILIES["ambiguous chain"], 10 * MAX_CHARACTERS)[-1]
    seconds, outcome = timed(parser, over, args.repeats)
    print(f"{'past the limit':24} {len(over)} chars: {outcome} in {seconds * 1000:.2f} ms")
    print(f"slowest under the limit: {slowest[0] * 1000:.1f} ms: {slowest[1]!r}")


if __name__ == "__main__":
    main()
