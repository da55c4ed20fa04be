#!/usr/bin/env python3
"""Groups the race reports of a valgrind helgrind or drd log (c_tests/threads.md).

usage: scripts/race_triage.py LOG [--pairs]

Helgrind and drd order accesses only by pthread calls and lock-prefixed atomics they
model: Rust's std Mutex, Condvar and Once are futex-based and rayon's latches are
atomics plus futex sleeps, so every access ordered only by them is reported. A report
(a distinct context: one stack pair) is classed by the frames and threads involved, the
first rule that matches:

  atomic          an access is an atomic instruction (core::sync::atomic, Arc counts)
  std-internal    no softgl or rayon frame on either stack (thread start, TLS, Once)
  rayon-handoff   one side on a rayon worker, the other on a GL thread: data handed
                  into a job (a tile's primitives, a draw snapshot) or out of it,
                  ordered by the job's latch
  rayon-internal  rayon / crossbeam frames only (queues, sleep, registry)
  worker-worker   both on rayon workers: jobs of different frames or contexts on the
                  same pool (memory freed by one job and reused by a later one)
  gl-threads      both on GL threads (the test's render threads and main thread):
                  shared objects; these are listed by their top softgl frames, each to
                  be matched by hand with the Mutex that guards it

Threads are told apart by the stack that created them (rayon_core::registry for
workers). For drd the other side is the thread of the "Other segment".
"""
import re
import sys
from collections import Counter, defaultdict

HG = re.compile(r"==\d+== Possible data race during \w+ of size \d+ at \S+ by thread #(\d+)")
HG_PREV = re.compile(r"==\d+== This conflicts with a previous \w+ of size \d+ by thread #(\d+)")
DRD = re.compile(r"==\d+== Conflicting \w+ by thread (\d+) at")
DRD_PREV = re.compile(r"==\d+== Other segment start \(thread (\d+)\)")
FRAME = re.compile(r"==\d+==\s+(?:at|by) 0x[0-9A-Fa-f]+: (.*?)(?: \(([^)]*)\))?$")
CREATED_HG = re.compile(r"==\d+== Thread #(\d+) was created")
CREATED_DRD = re.compile(r"==\d+== (?:drd_post_thread_create|thread (\d+) was created|Creating thread)")


def is_softgl(name):
    return re.match(r"(<)?(softgl|<impl softgl)::|softgl::", name) is not None and not name.startswith(
        ("<alloc", "<core", "<std", "alloc::", "core::", "std::"))


def is_rayon(name):
    return re.match(r"(<)?(rayon|rayon_core|crossbeam\w*)::", name) is not None


def parse(lines):
    """Reports as [(thread, stack), (thread or None, stack)] and the thread roles."""
    roles = {}
    reps = []
    cur = None
    creating = None
    collecting = False
    for line in lines:
        m = CREATED_HG.search(line)
        if m:
            creating = int(m.group(1))
            roles.setdefault(creating, "gl")
            collecting = False
            cur = None
            continue
        if creating is not None:
            fm = FRAME.search(line)
            if fm:
                if "rayon_core::registry" in fm.group(1):
                    roles[creating] = "rayon"
                continue
            if line.rstrip().endswith("==") or "----" in line:
                creating = None
        m = HG.search(line) or DRD.search(line)
        if m:
            cur = [[int(m.group(1)), []]]
            reps.append(cur)
            collecting = True
            continue
        m = HG_PREV.search(line) or DRD_PREV.search(line)
        if m and cur is not None:
            cur.append([int(m.group(1)), []])
            collecting = True
            continue
        if cur is None:
            continue
        if re.search(r"Address 0x|Allocation context|Locks held: \d+, at|==\d+== \s*$", line) and cur[-1][1]:
            collecting = False
            continue
        fm = FRAME.search(line)
        if fm and collecting:
            cur[-1][1].append(fm.group(1))
    return reps, roles


DRD_MODE = [False]
JOB = re.compile(r"bridge_producer_consumer|join_context|rayon_core::job|StackJob|HeapJob")


def classify(rep, roles):
    stacks = [s for _, s in rep]
    threads = [t for t, _ in rep]
    if any(re.search(r"atomic_(load|store|compare_exchange|fetch|swap|sub|add|or|and)|core::sync::atomic",
                     n) for s in stacks for n in s[:2]):
        return "atomic"
    soft = [any(is_softgl(n) for n in s) for s in stacks]
    ray = [any(is_rayon(n) for n in s) for s in stacks]
    if not any(soft) and not any(ray):
        return "std-internal"
    role = [roles.get(t, "gl") for t in threads]
    if (len(role) == 2 and set(role) == {"rayon", "gl"}) or (DRD_MODE[0] and role == ["rayon"]):
        return "rayon-handoff"
    if not any(soft):
        return "rayon-internal"
    if role and all(r == "rayon" for r in role):
        return "worker-worker"
    return "gl-threads"


def top_softgl(stack):
    return next((re.sub(r"::h[0-9a-f]{16}$", "", n) for n in stack if is_softgl(n)), "(no softgl frame)")


def main():
    lines = open(sys.argv[1], errors="replace").read().splitlines()
    reps, roles = parse(lines)
    drd = not any(r == "rayon" for r in roles.values())
    DRD_MODE[0] = drd
    if drd:
        # drd names no creator and its other side is where the other thread's segment
        # started, not an access: a report is classed by its access stack alone, and
        # the access is on the worker side when it runs inside a rayon job.
        reps = [[(("job" if any(JOB.search(n) for n in rep[0][1]) else "gl"), rep[0][1])]
                for rep in reps]
        roles = {"job": "rayon", "gl": "gl"}
    count = Counter()
    pairs = defaultdict(Counter)
    for rep in reps:
        c = classify(rep, roles)
        count[c] += 1
        if c in ("gl-threads", "worker-worker"):
            pairs[c][" <-> ".join(top_softgl(s) for _, s in rep)] += 1
    if drd:
        print(f"{len(reps)} reports (distinct contexts), classed by the access stack (drd)")
    else:
        print(f"{len(reps)} reports (distinct contexts); threads: "
              f"{sum(r == 'rayon' for r in roles.values())} rayon workers, "
              f"{sum(r == 'gl' for r in roles.values())} others")
    for c in ["atomic", "std-internal", "rayon-handoff", "rayon-internal", "worker-worker", "gl-threads"]:
        print(f"  {c:15} {count[c]:5}")
    if "--pairs" in sys.argv:
        for c, ps in pairs.items():
            print(f"{c} (top softgl frame of the access <-> of the earlier one):")
            for p, n in ps.most_common():
                print(f"  {n:4}  {p}")


main()
