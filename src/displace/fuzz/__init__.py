"""Layer 9, fuzz: displace's own fuzzer, structure-aware mutations of valid riddles, each case checked end to end.

:mod:`.mutate` makes the cases, :mod:`.oracle` replays answers independently of
the verifier, :mod:`.run` runs cases and writes findings, :mod:`.shrink` cuts a
finding down to the smallest riddle that still shows its defect
(``scripts/fuzz.py`` on the command line, ``tests/fuzz/`` in CI).
"""
