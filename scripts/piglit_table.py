#!/usr/bin/env python3
"""Runs piglit's OpenGL 1.x tests on softgl and on Mesa's llvmpipe under one Xvfb (which
this script starts) and writes a Markdown table: test, softgl result, llvmpipe result.

Usage: scripts/piglit_table.py [--lib FILE] [--out FILE] [--jobs N] [--timeout S] [--only RE]
       scripts/piglit_table.py --write-list

The tests are those of issue 5's list, committed as c_tests/piglit_list.txt (one name a
line; --write-list regenerates it from Debian's piglit package, apt-get install piglit
xvfb: every test under spec@!opengl 1.0 ... 1.5 and the groups in GROUPS), their commands
read from the package's opengl.xml. Each test
binary runs with -auto, PIGLIT_PLATFORM=glx, and for softgl LD_LIBRARY_PATH pointing at a
folder where libGL.so.1 is softgl (FILE, default target/release/libsoftgl.so, else
target/debug/libsoftgl.so). A test still running after the timeout counts as "timeout"; one
killed by a signal as "crash". c_tests/piglit_pass.txt is the subset tests/piglit.rs runs.
After the table comes each test llvmpipe passes and softgl does not, with the reason given
for it in c_tests/piglit_reasons.txt (lines `test -- reason`).
"""

import argparse
import ast
import collections
import gzip
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor

PIGLIT = os.environ.get("PIGLIT_DIR", "/usr/lib/x86_64-linux-gnu/piglit")
GROUPS = [
    r"!opengl 1\.[0-5]",
    "arb_depth_texture",
    "arb_texture_cube_map",
    "arb_vertex_buffer_object",
    "sgis_generate_mipmap",
    "arb_point_sprite",
    "ext_texture_lod_bias",
    "ext_texture_env_combine",
    "ext_fog_coord",
    "arb_texture_env_crossbar",
    "arb_point_parameters",
    "arb_occlusion_query",
    "arb_framebuffer_object",
    "ext_framebuffer_object",
    "ext_framebuffer_blit",
    "ext_packed_depth_stencil",
]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


LIST = os.path.join(ROOT, "c_tests", "piglit_list.txt")
REASONS = os.path.join(ROOT, "c_tests", "piglit_reasons.txt")


def all_tests():
    """(name, argv) of every test in piglit's opengl.xml, in its order."""
    tree = ET.parse(gzip.open(os.path.join(PIGLIT, "tests", "opengl.xml.gz")))
    for t in tree.getroot():
        opts = {o.get("name"): o.get("value") for o in t.findall("option")}
        yield t.get("name"), ast.literal_eval(opts["command"])


def write_list():
    want = re.compile(r"^spec@(%s)@" % "|".join(GROUPS))
    names = [n for n, _ in all_tests() if want.match(n)]
    with open(LIST, "w") as f:
        f.write("# issue 5's piglit tests (scripts/piglit_table.py --write-list), one a line\n")
        f.write("".join(n + "\n" for n in names))
    print("piglit_table.py: wrote %s (%d tests)" % (LIST, len(names)))


def tests(only):
    """(name, argv) of the committed list's tests, in opengl.xml's order."""
    with open(LIST) as f:
        listed = {l.rstrip("\n") for l in f if l.strip() and not l.startswith("#")}
    out = [(n, a) for n, a in all_tests() if n in listed and not (only and not re.search(only, n))]
    missing = listed - {n for n, _ in all_tests()}
    for n in sorted(missing):
        if not only or re.search(only, n):
            out.append((n, ["(not in this piglit)"]))
    return out


def reasons():
    """test name -> why softgl does not pass it, from c_tests/piglit_reasons.txt."""
    out = {}
    if os.path.exists(REASONS):
        with open(REASONS) as f:
            for line in f:
                if line.strip() and not line.startswith("#") and " -- " in line:
                    name, why = line.rstrip("\n").split(" -- ", 1)
                    out[name.strip()] = why.strip()
    return out


def answers(display):
    """Whether the X server on `display` completes a connection (xdpyinfo)."""
    try:
        return subprocess.run(
            ["xdpyinfo", "-display", display],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        ).returncode == 0
    except FileNotFoundError:
        import socket

        s = socket.socket(socket.AF_UNIX)
        try:
            s.connect("/tmp/.X11-unix/X" + display[1:])
            return True
        except OSError:
            return False
        finally:
            s.close()


def start_xvfb():
    for n in range(4000, 4100):
        if os.path.exists("/tmp/.X11-unix/X%d" % n) or os.path.exists("/tmp/.X%d-lock" % n):
            continue
        p = subprocess.Popen(
            ["Xvfb", ":%d" % n, "-screen", "0", "1024x768x24", "-nolisten", "tcp", "-noreset"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        for _ in range(200):
            if p.poll() is not None:
                break
            # Ready when it answers a client, not when its socket appears.
            if os.path.exists("/tmp/.X11-unix/X%d" % n) and answers(":%d" % n):
                return p, ":%d" % n
            time.sleep(0.05)
        p.kill()
    sys.exit("piglit_table.py: could not start Xvfb")


def run(argv, env, timeout):
    """piglit's last result for one run, or how the process ended without one."""
    exe = os.path.join(PIGLIT, "bin", argv[0])
    if not os.path.exists(exe):
        return "missing"
    for _ in range(2):
        try:
            p = subprocess.run(
                [exe] + argv[1:] + ["-auto"],
                env=env,
                cwd=PIGLIT,
                stdin=subprocess.DEVNULL,
                capture_output=True,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired:
            return "timeout"
        text = (p.stdout + p.stderr).decode("utf-8", "replace")
        # A busy X server refusing a connection is not the GL's doing: retry once.
        if "XOpenDisplay failed" not in text:
            break
    found = re.findall(r'PIGLIT: \{"result": "(\w+)"', text)
    if p.returncode < 0:
        return "crash"
    return found[-1] if found else "noresult"


def write_table(out, rows):
    """Writes the Markdown table of `rows` (test, softgl, llvmpipe) to `out`."""
    count = collections.Counter()
    for _, s, m in rows:
        count["softgl " + s] += 1
        count["llvmpipe " + m] += 1
    summary = [
        "%s: %s"
        % (
            who,
            ", ".join(
                "%d %s" % (v, k.split(" ", 1)[1])
                for k, v in sorted(count.items())
                if k.startswith(who + " ")
            ),
        )
        for who in ("softgl", "llvmpipe")
    ]
    with open(out, "w") as f:
        f.write("| test | softgl | llvmpipe |\n|---|---|---|\n")
        for name, s, m in rows:
            f.write("| %s | %s | %s |\n" % (name.replace("|", "\\|"), s, m))
        f.write("\n" + "\n\n".join(summary) + "\n")
        why = reasons()
        behind = [(n, s) for n, s, m in rows if m == "pass" and s != "pass"]
        f.write(
            "\n## Tests llvmpipe passes and softgl does not (%d)\n\n"
            "Reasons from c_tests/piglit_reasons.txt.\n\n"
            "| test | softgl | reason |\n|---|---|---|\n" % len(behind)
        )
        for name, s in behind:
            f.write(
                "| %s | %s | %s |\n"
                % (name.replace("|", "\\|"), s, why.get(name, "(no reason recorded)").replace("|", "\\|"))
            )
    print("\n".join(summary))
    print("piglit_table.py: wrote %s (%d tests)" % (out, len(rows)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lib", help="softgl library (default: target/release, else target/debug)")
    ap.add_argument("--out", default="piglit_table.md")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--only", help="regular expression the test names must match")
    ap.add_argument("--write-list", action="store_true", help="regenerate %s" % LIST)
    ap.add_argument(
        "--reasons-only", action="store_true", help="rewrite --out's table with the current reasons, running nothing"
    )
    a = ap.parse_args()
    if a.write_list:
        return write_list()
    if a.reasons_only:
        with open(a.out) as f:
            rows = [
                tuple(c.strip().replace("\\|", "|") for c in re.split(r" (?<!\\)\| ", l.strip()[2:-2]))
                for l in f.read().split("\n## ")[0].splitlines()
                if l.startswith("| spec@") or l.startswith("| glx@")
            ]
        return write_table(a.out, rows)
    lib = a.lib
    if not lib:
        for cand in ("target/release/libsoftgl.so", "target/debug/libsoftgl.so"):
            if os.path.exists(os.path.join(ROOT, cand)):
                lib = os.path.join(ROOT, cand)
                break
    if not lib or not os.path.exists(lib):
        sys.exit("piglit_table.py: no libsoftgl.so (cargo build first, or --lib)")
    names = tempfile.mkdtemp(prefix="softgl-names-")
    subprocess.run([os.path.join(ROOT, "scripts/install.sh"), "--names-only", names, lib], check=True)

    xvfb, display = start_xvfb()
    try:
        base = dict(os.environ, DISPLAY=display, PIGLIT_PLATFORM="glx")
        base.pop("LD_PRELOAD", None)
        base.pop("LD_LIBRARY_PATH", None)
        soft = dict(base, LD_LIBRARY_PATH=names)
        mesa = dict(base, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe")
        todo = tests(a.only)

        def both(t):
            return t[0], run(t[1], soft, a.timeout), run(t[1], mesa, a.timeout)

        with ThreadPoolExecutor(a.jobs) as ex:
            rows = list(ex.map(both, todo))
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(names, ignore_errors=True)

    write_table(a.out, rows)


if __name__ == "__main__":
    main()
