"""The faces: thin layers over the Session API (REPL, script runner, dump/diff, bench)."""
