#!/usr/bin/env python3
"""Runs piglit the way piglit runs — `piglit run`, which adds -fbo to every concurrent test —
on softgl and on Mesa's llvmpipe in one session under one Xvfb (started with -noreset), and
writes a Markdown table of both results with the reason for every test llvmpipe passes and
softgl does not.

Usage:
  scripts/piglit_table.py [--lib FILE] [--lists gl1x,ext] [--out FILE] [--jobs N]
                          [--timeout S] [--results DIR] [--only RE]
  scripts/piglit_table.py --write-lists [--lib FILE]

The lists (one test name a line, what `piglit run --test-list` reads):
- c_tests/piglit_list.txt, "gl1x": every test of spec@!opengl 1.0 ... 1.5 and the GL 1.x
  extension groups in GROUPS;
- c_tests/piglit_ext_list.txt, "ext": every test named spec@<extension>@... for each name in
  softgl's GL_EXTENSIONS (read from the library through `softgl info`, or from
  src/commands/get.rs), less those already in the first list. --write-lists regenerates both
  from Debian's piglit package (apt-get install piglit xvfb) and `piglit print-cmd`.

softgl is reached as a user reaches it: a folder where libGL.so.1 is softgl (FILE, default
target/release/libsoftgl.so, else target/debug/libsoftgl.so) first on LD_LIBRARY_PATH and
libGL.so.1 preloaded; llvmpipe is Mesa's libGL with GALLIUM_DRIVER=llvmpipe. Both runs write
piglit's own results (DIR/softgl-LIST and DIR/llvmpipe-LIST, results.json uncompressed), and
the table is read from those files. Reasons come from c_tests/piglit_reasons.txt (lines
`test -- reason`).
"""

import argparse
import collections
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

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
]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LISTS = {
    "gl1x": os.path.join(ROOT, "c_tests", "piglit_list.txt"),
    "ext": os.path.join(ROOT, "c_tests", "piglit_ext_list.txt"),
}
REASONS = os.path.join(ROOT, "c_tests", "piglit_reasons.txt")
RESULTS = ("pass", "fail", "skip", "crash", "timeout", "warn", "notrun")


def piglit_names():
    """Every test name of piglit's opengl profile, in its order (`piglit print-cmd`)."""
    out = subprocess.run(
        ["piglit", "print-cmd", "--format", "{name}", "opengl"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return [l.strip() for l in out.splitlines() if l.strip()]


def claimed_extensions(lib):
    """softgl's GL_EXTENSIONS: what `softgl info` prints, else the constant in get.rs."""
    exe = os.path.join(os.path.dirname(lib), "softgl")
    if os.path.exists(exe):
        p = subprocess.run([exe, "info"], capture_output=True, text=True)
        found = re.findall(r"\bGL_[A-Z0-9]+_\w+", p.stdout)
        if found:
            return sorted(set(found))
    with open(os.path.join(ROOT, "src", "commands", "get.rs")) as f:
        m = re.search(r'pub const EXTENSIONS: &str = "([^"]*)"', f.read())
    return sorted(set(m.group(1).replace("\\0", "").split()))


def write_lists(lib):
    names = piglit_names()
    gl1x = re.compile(r"^spec@(%s)@" % "|".join(GROUPS))
    first = [n for n in names if gl1x.match(n)]
    exts = [e[3:].lower() for e in claimed_extensions(lib)]
    by_ext = re.compile(r"^spec@(%s)@" % "|".join(re.escape(e) for e in exts))
    taken = set(first)
    second = [n for n in names if by_ext.match(n) and n not in taken]
    with open(LISTS["gl1x"], "w") as f:
        f.write("# piglit's GL 1.x tests (scripts/piglit_table.py --write-lists), one a line\n")
        f.write("".join(n + "\n" for n in first))
    with open(LISTS["ext"], "w") as f:
        f.write(
            "# piglit's tests of every extension softgl claims, beyond piglit_list.txt\n"
            "# (scripts/piglit_table.py --write-lists), one a line\n"
        )
        f.write("".join(n + "\n" for n in second))
    print("piglit_table.py: %d GL 1.x tests, %d claimed-extension tests" % (len(first), len(second)))


def listed(path, only):
    with open(path) as f:
        names = [l.split("#")[0].strip() for l in f]
    return [n for n in names if n and not (only and not re.search(only, n))]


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
    """An Xvfb of our own, -noreset so that it outlives each test's connection; ready once
    its socket exists and it answers."""
    for n in range(4000, 4100):
        if os.path.exists("/tmp/.X11-unix/X%d" % n) or os.path.exists("/tmp/.X%d-lock" % n):
            continue
        p = subprocess.Popen(
            ["Xvfb", ":%d" % n, "-screen", "0", "1024x768x24", "-nolisten", "tcp", "-noreset"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        deadline = time.time() + 30
        while time.time() < deadline and p.poll() is None:
            # Ready when it answers a client, not when its socket appears.
            if os.path.exists("/tmp/.X11-unix/X%d" % n) and answers(":%d" % n):
                return p, ":%d" % n
            time.sleep(0.05)
        p.kill()
    sys.exit("piglit_table.py: could not start Xvfb")


def piglit_run(test_list, env, results, jobs, timeout):
    """`piglit run` over `test_list`; returns test name -> (result, what it printed)."""
    cmd = [
        "piglit", "run", "opengl",
        "--test-list", test_list,
        "--ignore-missing",
        "-p", "glx",
        "-j", str(jobs),
        "--timeout", str(int(timeout)),
        "-l", "dummy",
        "-o", results,
    ]
    subprocess.run(cmd, env=dict(env, PIGLIT_COMPRESSION="none"), check=True,
                   stdout=subprocess.DEVNULL)
    return read_results(results)


def read_results(results):
    with open(os.path.join(results, "results.json")) as f:
        tests = json.load(f)["tests"]
    return {n: (t["result"], t.get("out", "") + t.get("err", "")) for n, t in tests.items()}


def write_table(out, sections):
    """sections: (title, [(test, softgl, llvmpipe)]). Writes both tables and the reasons."""
    why = reasons()
    with open(out, "w") as f:
        f.write("# piglit, run by `piglit run` (-fbo for concurrent tests), softgl beside llvmpipe\n\n")
        f.write("Written by scripts/piglit_table.py.\n\n")
        f.write("| list | driver | " + " | ".join(RESULTS) + " |\n|---|---|" + "---:|" * len(RESULTS) + "\n")
        for title, rows in sections:
            for who, col in (("softgl", 1), ("llvmpipe", 2)):
                c = collections.Counter(r[col] for r in rows)
                f.write("| %s | %s | %s |\n" % (title, who, " | ".join(str(c[k]) for k in RESULTS)))
                print("%s %s: %s" % (title, who, ", ".join("%d %s" % (c[k], k) for k in RESULTS if c[k])))
        for title, rows in sections:
            behind = [(n, s) for n, s, m in rows if m == "pass" and s != "pass"]
            f.write(
                "\n## %s: tests llvmpipe passes and softgl does not (%d)\n\n"
                "| test | softgl | reason |\n|---|---|---|\n" % (title, len(behind))
            )
            for name, s in behind:
                f.write("| %s | %s | %s |\n" % (
                    name.replace("|", "\\|"), s,
                    why.get(name, "(no reason recorded)").replace("|", "\\|")))
            bad = [(n, s) for n, s, m in rows if s in ("fail", "crash", "timeout") and m != "pass"]
            f.write("\n## %s: tests softgl fails, crashes or times out on where llvmpipe does too (%d)\n\n"
                    "| test | softgl | llvmpipe | reason |\n|---|---|---|---|\n" % (title, len(bad)))
            for name, s in bad:
                m = dict((n, mm) for n, _, mm in rows)[name]
                f.write("| %s | %s | %s | %s |\n" % (
                    name.replace("|", "\\|"), s, m,
                    why.get(name, "(no reason recorded)").replace("|", "\\|")))
        for title, rows in sections:
            f.write("\n## %s: every test\n\n| test | softgl | llvmpipe |\n|---|---|---|\n" % title)
            for name, s, m in rows:
                f.write("| %s | %s | %s |\n" % (name.replace("|", "\\|"), s, m))
    print("piglit_table.py: wrote %s" % out)


def default_lib():
    for cand in ("target/release/libsoftgl.so", "target/debug/libsoftgl.so"):
        if os.path.exists(os.path.join(ROOT, cand)):
            return os.path.join(ROOT, cand)
    sys.exit("piglit_table.py: no libsoftgl.so (cargo build first, or --lib)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lib", help="softgl library (default: target/release, else target/debug)")
    ap.add_argument("--lists", default="gl1x,ext", help="which lists: gl1x, ext or both")
    ap.add_argument("--out", default="piglit_table.md")
    ap.add_argument("--results", help="where piglit writes its results (default: a temporary folder)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--only", help="regular expression the test names must match")
    ap.add_argument("--llvmpipe-from", metavar="DIR",
                    help="take llvmpipe's results from an earlier run's --results DIR instead of "
                    "running it again (same Mesa, same lists)")
    ap.add_argument("--write-lists", action="store_true", help="regenerate the list files")
    a = ap.parse_args()
    lib = os.path.abspath(a.lib or default_lib())
    if a.write_lists:
        return write_lists(lib)
    results = a.results or tempfile.mkdtemp(prefix="softgl-piglit-")
    os.makedirs(results, exist_ok=True)
    names = tempfile.mkdtemp(prefix="softgl-names-")
    subprocess.run([os.path.join(ROOT, "scripts/install.sh"), "--names-only", names, lib],
                   check=True, stdout=subprocess.DEVNULL)
    xvfb, display = start_xvfb()
    sections = []
    try:
        base = dict(os.environ, DISPLAY=display, PIGLIT_PLATFORM="glx")
        for k in ("LD_PRELOAD", "LD_LIBRARY_PATH", "GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE"):
            base.pop(k, None)
        drivers = {
            "softgl": dict(base, LD_LIBRARY_PATH=names, LD_PRELOAD=os.path.join(names, "libGL.so.1")),
            "llvmpipe": dict(base, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe"),
        }
        for key in a.lists.split(","):
            todo = listed(LISTS[key], a.only)
            tl = os.path.join(results, key + ".txt")
            with open(tl, "w") as f:
                f.write("".join(n + "\n" for n in todo))
            got = {}
            for who, env in drivers.items():
                if who == "llvmpipe" and a.llvmpipe_from:
                    got[who] = read_results(os.path.join(a.llvmpipe_from, "llvmpipe-" + key))
                    continue
                t = time.time()
                got[who] = piglit_run(tl, env, os.path.join(results, "%s-%s" % (who, key)), a.jobs, a.timeout)
                print("piglit_table.py: %s on %s: %d tests in %.0f s" % (key, who, len(got[who]), time.time() - t))
            rows = [(n, got["softgl"].get(n, ("notrun",))[0], got["llvmpipe"].get(n, ("notrun",))[0]) for n in todo]
            sections.append((key, rows))
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(names, ignore_errors=True)
    write_table(a.out, sections)
    print("piglit_table.py: piglit's results are in %s" % results)


if __name__ == "__main__":
    main()
