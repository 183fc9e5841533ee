#!/usr/bin/env python3
"""Measure how glint fares on real-world GLSL corpora, against glslang as the reference.

Usage:
    scripts/measure-corpus.py --glint PATH [--out FILE] [--jobs N] COLLECTION_DIR...

Each COLLECTION_DIR holds the shader files of one collection (flat, the stage as the file
extension: .vert .frag .comp .geom .tesc .tese .mesh .task), a MANIFEST.tsv
(`name<TAB>stage<TAB>path`, stage `include` for files that are only #included) and
optionally a PROGRAMS.tsv (`program<TAB>vertex<TAB>fragment`).

What it measures, for every item:
  * items: each stage file of MANIFEST.tsv alone (includes are not items), and each
    program of PROGRAMS.tsv as one two-file item (vertex + fragment);
  * dialect: "vulkan" if a file of the item has `#version` 440 or above without
    `compatibility`, or uses `set =` (in a layout), `push_constant`, `constant_id`,
    GL_KHR_vulkan_glsl, gl_VertexIndex, gl_InstanceIndex, subpassInput, or a separate
    texture (`texture2D name;`) or `sampler` type; otherwise "gl";
  * glslang: `glslangValidator -V --target-env vulkan1.1 -I DIR FILES` for vulkan items,
    `glslangValidator -l -I DIR FILES` for gl items; accepted = exit status 0;
  * glint: `GLINT check --message-format json -A warnings -I DIR FILES`: its exit status and
    the first error object of its JSON output on stderr (code, line, column, message).
Each command runs with a 20 s timeout (--timeout) in a scratch directory (glslang's -V
writes .spv files into the working directory).

Output: a TSV (--out FILE, default stdout) with the columns
    collection item dialect glslang glint_exit code line column message
(item is the file name, or `program:NAME` for a PROGRAMS.tsv row; glint_exit is the exit
status, `timeout`, or `noexec` when the binary could not be run), and a summary on
stderr: per collection and dialect the number of items, glslang accepts, glint accepts
among those glslang accepts, glint exit status 3 (internal errors), glint accepts where
glslang rejects, and the 25 commonest (code, message) classes among glint failures on items
glslang accepts, with quoted names and numbers in the message replaced by X.

Standard library only.
"""

import argparse
import collections
import concurrent.futures
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

STAGES = ("vert", "frag", "comp", "geom", "tesc", "tese", "mesh", "task")

VERSION_RE = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)[ \t]*(\w+)?", re.M)
VULKAN_RES = [
    re.compile(r"\blayout\s*\([^)]*\bset\s*="),
    re.compile(r"\bpush_constant\b"),
    re.compile(r"\bconstant_id\b"),
    re.compile(r"\bGL_KHR_vulkan_glsl\b"),
    re.compile(r"\bgl_VertexIndex\b"),
    re.compile(r"\bgl_InstanceIndex\b"),
    re.compile(r"\b[iu]?subpassInput(MS)?\b"),
    # A separate texture type used as a declaration's type (`texture2D tex;`), not the
    # legacy `texture2D(...)` function call.
    re.compile(
        r"\b[iu]?texture(1D|2D|3D|Cube|2DRect|Buffer)(Array)?(MS)?(Array)?\s+[A-Za-z_]\w*\s*[;\[,]"
    ),
    re.compile(r"\bsampler(Shadow)?\s+[A-Za-z_]\w*\s*[;\[,]"),
]
COMMENT_RE = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)


def strip_comments(text):
    return COMMENT_RE.sub(" ", text)


def file_dialect(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = strip_comments(f.read())
    except OSError:
        return "gl"
    m = VERSION_RE.search(text)
    if m and int(m.group(1)) >= 440 and (m.group(2) or "") != "compatibility":
        return "vulkan"
    if any(r.search(text) for r in VULKAN_RES):
        return "vulkan"
    return "gl"


def read_tsv(path):
    with open(path, encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    if not rows:
        return []
    header = rows[0]
    return [dict(zip(header, r)) for r in rows[1:] if r]


def load_items(coll_dir):
    """[(collection, item_name, [files])] for one collection directory."""
    coll = os.path.basename(os.path.normpath(coll_dir))
    items = []
    manifest = os.path.join(coll_dir, "MANIFEST.tsv")
    for row in read_tsv(manifest):
        if row.get("stage") in STAGES:
            items.append((coll, row["name"], [os.path.join(coll_dir, row["name"])]))
    programs = os.path.join(coll_dir, "PROGRAMS.tsv")
    if os.path.exists(programs):
        for row in read_tsv(programs):
            files = [os.path.join(coll_dir, row["vertex"]), os.path.join(coll_dir, row["fragment"])]
            items.append((coll, "program:" + row["program"], files))
    return items


def run(cmd, timeout, cwd):
    """(exit status or 'timeout' or 'noexec', stdout, stderr)."""
    try:
        p = subprocess.run(
            cmd, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=timeout
        )
        return (
            p.returncode,
            p.stdout.decode("utf-8", "replace"),
            p.stderr.decode("utf-8", "replace"),
        )
    except subprocess.TimeoutExpired:
        return ("timeout", "", "")
    except OSError as e:
        return ("noexec", "", str(e))


def first_error(stderr):
    """The first JSON object on stderr whose severity is error (else the first object)."""
    objs = []
    for line in stderr.splitlines():
        line = line.strip()
        if not line.startswith("{"):
            continue
        try:
            o = json.loads(line)
        except ValueError:
            continue
        if isinstance(o, dict):
            objs.append(o)
    for o in objs:
        if o.get("severity") == "error":
            return o
    return objs[0] if objs else None


def clean(s):
    return re.sub(r"[\t\r\n]+", " ", str(s))


def measure(item, args):
    coll, name, files = item
    folder = os.path.dirname(os.path.abspath(files[0]))
    files = [os.path.abspath(f) for f in files]
    dialect = "vulkan" if any(file_dialect(f) == "vulkan" for f in files) else "gl"
    with tempfile.TemporaryDirectory(prefix="measure-corpus-") as scratch:
        if dialect == "vulkan":
            gcmd = [args.glslang, "-V", "--target-env", "vulkan1.1", "-I" + folder] + files
        else:
            gcmd = [args.glslang, "-l", "-I" + folder] + files
        gstatus, _, _ = run(gcmd, args.timeout, scratch)
        glslang = "ok" if gstatus == 0 else "fail"
        # --message-format belongs to the check subcommand (glint rejects it before `check`).
        lcmd = [args.glint, "check", "--message-format", "json", "-A", "warnings", "-I", folder] + files
        status, _, err = run(lcmd, args.timeout, scratch)
    code = line = column = message = ""
    if status == "noexec":
        message = err[:160]
    elif status != 0:
        o = first_error(err)
        if o is not None:
            code = o.get("code") or ""
            line = "" if o.get("line") is None else o["line"]
            column = "" if o.get("column") is None else o["column"]
            message = (o.get("message") or "")[:160]
        elif status == "timeout":
            message = "timed out after %ss" % args.timeout
        else:
            message = err.strip().splitlines()[0][:160] if err.strip() else ""
    return {
        "collection": coll,
        "item": name,
        "dialect": dialect,
        "glslang": glslang,
        "glint_exit": status,
        "code": code,
        "line": line,
        "column": column,
        "message": clean(message),
    }


QUOTED_RE = re.compile(r"'[^']*'|\"[^\"]*\"|`[^`]*`")
NUMBER_RE = re.compile(r"\b\d+(\.\d+)?\b")


def message_class(code, message):
    m = QUOTED_RE.sub("X", message)
    m = NUMBER_RE.sub("X", m)
    return (code or "-", m)


def summarize(results, out):
    groups = collections.OrderedDict()
    for r in results:
        groups.setdefault((r["collection"], r["dialect"]), []).append(r)
    groups[("ALL", "all")] = results
    for (coll, dialect), rs in groups.items():
        g_ok = [r for r in rs if r["glslang"] == "ok"]
        l_ok = [r for r in g_ok if r["glint_exit"] == 0]
        exit3 = [r for r in rs if r["glint_exit"] == 3]
        only_glint = [r for r in rs if r["glslang"] != "ok" and r["glint_exit"] == 0]
        print(
            "%s / %s: %d items, glslang ok %d, glint ok %d of those, glint exit 3: %d, "
            "glint ok but glslang fail: %d"
            % (coll, dialect, len(rs), len(g_ok), len(l_ok), len(exit3), len(only_glint)),
            file=out,
        )
        classes = collections.Counter(
            message_class(r["code"], r["message"]) for r in g_ok if r["glint_exit"] != 0
        )
        for (code, msg), n in classes.most_common(25):
            print("    %4d  %s  %s" % (n, code, msg), file=out)


COLUMNS = ["collection", "item", "dialect", "glslang", "glint_exit", "code", "line", "column", "message"]


def main():
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--glint", required=True, help="path to the glint binary")
    ap.add_argument("--glslang", default="glslangValidator", help="glslangValidator to use")
    ap.add_argument("--out", help="TSV output file (default stdout)")
    ap.add_argument("--jobs", type=int, default=2, help="items measured in parallel (default 2)")
    ap.add_argument("--timeout", type=float, default=20, help="seconds per command (default 20)")
    ap.add_argument("collections", nargs="+", help="collection directories")
    args = ap.parse_args()

    items = []
    for d in args.collections:
        if not os.path.exists(os.path.join(d, "MANIFEST.tsv")):
            ap.error("%s: no MANIFEST.tsv" % d)
        items.extend(load_items(d))

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda it: measure(it, args), items))

    out = open(args.out, "w", encoding="utf-8", newline="") if args.out else sys.stdout
    try:
        out.write("\t".join(COLUMNS) + "\n")
        for r in results:
            out.write("\t".join(clean(r[c]) for c in COLUMNS) + "\n")
    finally:
        if args.out:
            out.close()
    summarize(results, sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
