#!/usr/bin/env python3
"""Cost against input size, as whole processes: glint compile, naga's CLI on a GLSL 450 port of
the same program, and glslangValidator -V on the port, over inputs from about 1 KB to 4 MiB.

    python3 benches/scaling/scaling.py [GLINT] > benches/scaling/scaling.csv
    python3 benches/scaling/scaling.py --plot benches/scaling/scaling.csv benches/scaling/scaling.svg

glint and naga are run twice: writing SPIR-V and WGSL (glint's default; glint checks the WGSL
too) and writing SPIR-V alone (`--target spirv`; what glslangValidator -V writes). Two
families of input: `functions` (N small functions of five lines each in a `#version 150`
fragment shader, main calling every 64th) and `uniforms` (N loose `uniform float`, main
reading two; its port is one std140 block of N members). A tool whose median passed 10 s is
not run on that family's larger inputs. Each point is the median of three
runs; time is wall-clock, memory the child's maximum resident set (GNU time). Prints CSV:
family,n,bytes,tool,seconds,max_rss_kb.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time


def functions(n, legacy):
    head = "#version 150\nout vec4 c;\n" if legacy else "#version 450\nlayout(location = 0) out vec4 c;\n"
    body = "".join(
        f"float f{i}(float x)\n{{\n    float y = x * {i % 97}.5 + 1.0;\n    return y * y - x;\n}}\n"
        for i in range(n)
    )
    calls = " + ".join(f"f{i}(0.5)" for i in range(0, n, 64)) or "0.0"
    return head + body + f"void main()\n{{\n    c = vec4({calls});\n}}\n"


def uniforms(n, legacy):
    if legacy:
        decls = "".join(f"uniform float u{i};\n" for i in range(n))
        return "#version 150\n" + decls + f"out vec4 c;\nvoid main() {{ c = vec4(u0 + u{n - 1}); }}\n"
    members = "".join(f"    float u{i};\n" for i in range(n))
    return (
        "#version 450\nlayout(std140, binding = 0) uniform U {\n" + members + "};\n"
        + f"layout(location = 0) out vec4 c;\nvoid main() {{ c = vec4(u0 + u{n - 1}); }}\n"
    )


def run(cmd):
    """Wall time and maximum resident set of one run, the command started by GNU time
    (whose own few MB are the floor of the memory column): a child forked from this Python
    process would count Python's resident set as its own, which Linux keeps across exec."""
    with tempfile.NamedTemporaryFile("r") as rss, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        p = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss.name] + cmd,
                           stdout=subprocess.DEVNULL, stderr=err)
        elapsed = time.perf_counter() - start
        if p.returncode != 0:
            err.seek(0)
            raise SystemExit(f"{' '.join(cmd)} failed: {err.read(2000).decode(errors='replace')}")
        return elapsed, int(rss.read().split()[-1])


def measure(glint):
    out = tempfile.mkdtemp(prefix="glint-scaling-")
    print("family,n,bytes,tool,seconds,max_rss_kb")
    sizes = {
        "functions": [12, 48, 190, 760, 3000, 12000, 46000],
        "uniforms": [50, 200, 800, 3200, 12800, 51200, 170000],
    }
    for family, gen in (("functions", functions), ("uniforms", uniforms)):
        # A tool whose median passed 10 s is not run on the family's larger inputs.
        slow = set()
        for n in sizes[family]:
            legacy = os.path.join(out, f"{family}{n}.frag")
            port = os.path.join(out, f"{family}{n}_450.frag")
            with open(legacy, "w") as f:
                f.write(gen(n, True))
            with open(port, "w") as f:
                f.write(gen(n, False))
            size = os.path.getsize(legacy)
            if size > 4 * 1024 * 1024:
                raise SystemExit(f"{legacy}: {size} bytes, over glint's 4 MiB limit")
            tools = {
                "glint": [glint, "compile", legacy, "-o", os.path.join(out, "g"), "-A", "warnings"],
                "naga": ["naga", "--input-kind", "glsl", "--shader-stage", "frag", port,
                         os.path.join(out, "n.spv"), os.path.join(out, "n.wgsl")],
                # SPIR-V alone, as glslangValidator -V writes.
                "glint-spirv": [glint, "compile", legacy, "--target", "spirv",
                                "-o", os.path.join(out, "gs"), "-A", "warnings"],
                "naga-spirv": ["naga", "--input-kind", "glsl", "--shader-stage", "frag", port,
                               os.path.join(out, "ns.spv")],
                "glslang": ["glslangValidator", "-V", port, "-o", os.path.join(out, "v.spv")],
            }
            for tool, cmd in tools.items():
                if tool in slow:
                    continue
                runs = [run(cmd) for _ in range(3)]
                t = statistics.median(r[0] for r in runs)
                m = statistics.median(r[1] for r in runs)
                if t > 10:
                    slow.add(tool)
                print(f"{family},{n},{size},{tool},{t:.4f},{m}", flush=True)


def plot(csv_path, svg_path):
    """A log-log chart per family: seconds against bytes, one line per tool."""
    import math

    rows = [line.strip().split(",") for line in open(csv_path) if not line.startswith("family")]
    colours = {"glint": "#c0392b", "naga": "#2471a3", "glslang": "#229954",
               "glint-spirv": "#e59866", "naga-spirv": "#85c1e9"}
    families = ["functions", "uniforms"]
    w, h, pad = 460, 340, 56
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * w}" height="{h + 30}" '
             'font-family="DejaVu Sans, sans-serif" font-size="11">',
             f'<rect width="{2 * w}" height="{h + 30}" fill="white"/>']
    for k, family in enumerate(families):
        pts = [(float(r[2]), float(r[4]), r[3]) for r in rows if r[0] == family]
        xs = [math.log10(p[0]) for p in pts]
        ys = [math.log10(max(p[1], 1e-4)) for p in pts]
        x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
        y0, y1 = math.floor(min(ys)), math.ceil(max(ys))
        ox = k * w
        sx = lambda v: ox + pad + (v - x0) / (x1 - x0) * (w - 2 * pad)
        sy = lambda v: h - pad + 20 - (v - y0) / (y1 - y0) * (h - 2 * pad)
        parts.append(f'<text x="{ox + w / 2}" y="16" text-anchor="middle" font-size="13">'
                     f'{family}: seconds against input bytes (log-log)</text>')
        parts.append(f'<rect x="{ox + pad}" y="{sy(y1)}" width="{w - 2 * pad}" '
                     f'height="{sy(y0) - sy(y1)}" fill="none" stroke="#444"/>')
        for e in range(x0, x1 + 1):
            parts.append(f'<text x="{sx(e)}" y="{sy(y0) + 14}" text-anchor="middle">1e{e}</text>')
        for e in range(y0, y1 + 1):
            parts.append(f'<line x1="{ox + pad}" x2="{ox + w - pad}" y1="{sy(e)}" y2="{sy(e)}" '
                         'stroke="#ddd"/>')
            parts.append(f'<text x="{ox + pad - 4}" y="{sy(e) + 4}" text-anchor="end">1e{e} s</text>')
        # Slope 1 from the first glint point: what linear cost looks like.
        first = [p for p in pts if p[2] == "glint"][0]
        lx, ly = math.log10(first[0]), math.log10(first[1])
        end = min(x1, lx + (y1 - ly))
        parts.append(f'<line x1="{sx(lx)}" y1="{sy(ly)}" x2="{sx(end)}" y2="{sy(ly + end - lx)}" '
                     'stroke="#999" stroke-dasharray="4 3"/>')
        for j, tool in enumerate(colours):
            line = sorted((math.log10(p[0]), math.log10(max(p[1], 1e-4))) for p in pts if p[2] == tool)
            d = " ".join(f"{sx(a):.1f},{sy(b):.1f}" for a, b in line)
            parts.append(f'<polyline points="{d}" fill="none" stroke="{colours[tool]}" stroke-width="2"/>')
            parts.append(f'<text x="{ox + pad + 8}" y="{sy(y1) + 16 + 14 * j}" fill="{colours[tool]}">{tool}</text>')
        parts.append(f'<text x="{ox + pad + 8}" y="{sy(y1) + 16 + 14 * len(colours)}" fill="#999">'
                     'slope 1 (linear)</text>')
    parts.append("</svg>")
    with open(svg_path, "w") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--plot":
        plot(sys.argv[2], sys.argv[3])
    else:
        measure(sys.argv[1] if len(sys.argv) > 1 else "target/release/glint")
