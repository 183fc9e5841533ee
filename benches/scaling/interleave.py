#!/usr/bin/env python3
"""Whole processes side by side: runs each command once per round, the commands alternating,
and prints each one's median and minimum wall time. Alternating keeps a machine whose speed
drifts from minute to minute (a shared VM) from favouring whichever command ran first.

    python3 benches/scaling/interleave.py ROUNDS 'CMD' 'CMD' ...

Each CMD is a shell command line run with `exec` (the shell's own start is in every command
alike); `{fresh}` in it becomes a new empty directory, made before the clock starts. Output
goes to /dev/null; a command that fails stops the run.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    rounds, commands = int(sys.argv[1]), sys.argv[2:]
    times = {c: [] for c in commands}
    devnull = os.open(os.devnull, os.O_WRONLY)
    for _ in range(rounds):
        for c in commands:
            line = c.replace("{fresh}", tempfile.mkdtemp(prefix="interleave-"))
            start = time.perf_counter()
            p = subprocess.run(["/bin/sh", "-c", "exec " + line], stdout=devnull, stderr=devnull)
            times[c].append(time.perf_counter() - start)
            if p.returncode != 0:
                raise SystemExit(f"{line}: exit status {p.returncode}")
    for c in commands:
        t = times[c]
        print(f"{statistics.median(t) * 1e3:9.2f} ms median {min(t) * 1e3:9.2f} ms min  {c}")


if __name__ == "__main__":
    main()
