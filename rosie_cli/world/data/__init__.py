"""Data files of the simulated world (catalogue, built-in worlds)."""
