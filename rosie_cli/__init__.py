"""rosie_cli: teach a simulated robot new tasks in restricted English, in one shot."""

__version__ = "0.1.0"
