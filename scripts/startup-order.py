#!/usr/bin/env python3
"""Writes src/startup.order: the functions of the `glint` binary that its common short
commands run, for the linker to lay out side by side (build.rs hands the file to lld as
--symbol-ordering-file).

A small compile is mostly starting a process, and the largest part of that is the kernel
mapping the binary's code in, 64 KB at a time, on first touch: spread over 9 MB, the
lecture's compile touched 72 such windows of code; laid out together, 16 (BENCHMARKS.md,
"Whole processes"). The list holds mangled names, which change only when a function's path
or generic arguments do, or a dependency's version or features: a name the binary no longer
has is skipped (the function goes where the linker puts it anyway), and tests/cli.rs fails
once too few of them are left. Run this again then:

    python3 scripts/startup-order.py

It builds the release binary, runs each command below under valgrind's callgrind (every
function executed, not a sample), keeps the binary's own functions and writes them sorted
by name. Needs valgrind and nm.

    python3 scripts/startup-order.py --check

says how many of the listed names the release binary (built as it is) still has, and fails
below nine in ten.
"""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "target", "release", "glint")
LECTURE = [os.path.join(ROOT, "shaders", "glsl", f) for f in ("lecture.vert", "lecture.frag")]
OUT = os.path.join(ROOT, "src", "startup.order")


def commands(out_dir):
    """The commands whose code goes first: the compiles, checks and reflections a build
    script, an editor's save hook or a student runs, on the lecture's program."""
    return [
        ["compile", *LECTURE, "-o", out_dir],
        ["compile", *LECTURE, "--target", "spirv", "-o", out_dir],
        ["check", *LECTURE],
        ["reflect", *LECTURE, "--format", "json"],
        ["--version"],
    ]


def executed(args, work):
    """The binary's functions that one run of `glint ARGS` executes (mangled names)."""
    out = os.path.join(work, "callgrind.out")
    subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--dump-instr=no",
         "--compress-strings=no", "--compress-pos=no", "--demangle=no", BINARY, *args],
        check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    names, obj = set(), None
    with open(out) as f:
        for line in f:
            if line.startswith("ob="):
                obj = line[3:].strip()
            elif line.startswith("fn=") and obj == BINARY:
                # callgrind marks a recursive call's frame with 'N.
                names.add(line[3:].strip().split("'")[0])
    return names


def defined_functions():
    nm = subprocess.run(["nm", "--defined-only", BINARY], check=True, capture_output=True,
                        text=True).stdout
    return {p[2] for p in (line.split() for line in nm.splitlines())
            if len(p) == 3 and p[1] in "tTwW"}


def check():
    with open(OUT) as f:
        listed = [line.strip() for line in f if line.strip()]
    present = len(set(listed) & defined_functions())
    print(f"{BINARY}: {present} of the {len(listed)} functions in {OUT}")
    if present * 10 < len(listed) * 9:
        raise SystemExit("the list is stale: run python3 scripts/startup-order.py")


def main():
    subprocess.run(["cargo", "build", "--release", "--bin", "glint"], cwd=ROOT, check=True)
    if sys.argv[1:] == ["--check"]:
        return check()
    names = set()
    with tempfile.TemporaryDirectory() as work:
        for args in commands(os.path.join(work, "out")):
            names |= executed(args, work)
    names &= defined_functions()
    with open(OUT, "w") as f:
        f.writelines(n + "\n" for n in sorted(names))
    print(f"{OUT}: {len(names)} functions", file=sys.stderr)


if __name__ == "__main__":
    main()
