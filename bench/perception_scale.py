"""Perception at scale (issue 14): ms per perceptual update against the object count.

For each size a kitchen is generated (``rosie_cli.world.generate.kitchen_world``: the
movement experiments' kitchen among desks, shelves and open cupboards with things on and in
them); the robot looks once around, then ``UPDATES`` perceptual updates are timed (the
camera's frame and anchoring, as the agent makes them) and their median printed: each after a
turn in place ("nothing moved": the camera comes back to poses whose rays it has cast), and
each after a turn and a drive ("after a move": every pose new), with how many things it
believes in, and (unless ``--no-script``) the wall time of a short script:
move taught once, then six moves.

    python bench/perception_scale.py [--sizes 10 50 100 200 400] [--seed 0] [--no-script]
"""

from __future__ import annotations

import argparse

from rosie_cli.faces.scale import perception_scale
from rosie_cli.world.generate import SIZES


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-script", action="store_true")
    ns = parser.parse_args()
    for size in ns.sizes:
        row = perception_scale((size,), ns.seed, not ns.no_script)[0]
        script = f", script {row['script_s']:6.2f} s" if "script_s" in row else ""
        print(f"N = {row['n']:4d} objects ({row['believed']:3d} believed): "
              f"{row['perception_ms']:7.2f} ms per perception update, "
              f"{row['moved_ms']:7.2f} ms after a move{script}", flush=True)


if __name__ == "__main__":
    main()
