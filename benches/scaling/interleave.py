#!/usr/bin/env python3
"""Whole processes side by side: runs each command once per round, the commands alternating,
and prints each one's median and minimum wall time. Alternating keeps a machine whose speed
drifts from minute to minute (a shared VM) from favouring whichever command ran first.

    python3 benches/scaling/interleave.py [--shell] ROUNDS 'CMD' 'CMD' ...

Each CMD is split into words as a shell would (quotes, no expansion) and started directly
(posix_spawn, as hyperfine -N does): the clock holds the command's own process, from the
spawn to its exit. Leading NAME=VALUE words set the command's environment. With --shell each
CMD runs as `/bin/sh -c 'exec CMD'` instead, the shell's own start (about 0.7 ms here) in
every command alike. `{fresh}` in a CMD becomes a new empty directory, made before the clock
starts. Output goes to /dev/null; a command that fails stops the run.
"""
import os
import shlex
import statistics
import sys
import tempfile
import time


def spawn(line, shell, devnull):
    """Starts `line`; returns its pid."""
    files = [(os.POSIX_SPAWN_DUP2, devnull, 1), (os.POSIX_SPAWN_DUP2, devnull, 2)]
    if shell:
        argv, env = ["/bin/sh", "-c", "exec " + line], os.environ
    else:
        argv, env = shlex.split(line), dict(os.environ)
        while argv and "=" in argv[0] and not argv[0].startswith(("/", ".")):
            name, value = argv.pop(0).split("=", 1)
            env[name] = value
    return os.posix_spawnp(argv[0], argv, env, file_actions=files)


def main():
    args = sys.argv[1:]
    shell = bool(args) and args[0] == "--shell"
    if shell:
        args = args[1:]
    if len(args) < 2:
        raise SystemExit(__doc__)
    rounds, commands = int(args[0]), args[1:]
    times = {c: [] for c in commands}
    devnull = os.open(os.devnull, os.O_WRONLY)
    for _ in range(rounds):
        for c in commands:
            line = c.replace("{fresh}", tempfile.mkdtemp(prefix="interleave-"))
            start = time.perf_counter()
            pid = spawn(line, shell, devnull)
            _, status = os.waitpid(pid, 0)
            times[c].append(time.perf_counter() - start)
            if status != 0:
                raise SystemExit(f"{line}: wait status {status}")
    for c in commands:
        t = times[c]
        print(f"{statistics.median(t) * 1e3:9.2f} ms median {min(t) * 1e3:9.2f} ms min  {c}")


if __name__ == "__main__":
    main()
