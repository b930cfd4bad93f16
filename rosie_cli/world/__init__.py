"""The simulated world: scene, robot, perception, clock, world files and experimenter.

The agent uses only :mod:`rosie_cli.world.types`, :mod:`rosie_cli.world.geometry` and the
facade :class:`rosie_cli.world.simulation.Simulation`.
"""
