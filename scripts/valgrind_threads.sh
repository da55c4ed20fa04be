#!/bin/sh
# Runs tests/threads.rs (4 render threads in one share group) under valgrind helgrind
# and drd and classes every reported race with scripts/race_triage.py
# (c_tests/threads.md explains the classes and the figures of the last run).
# Usage: scripts/valgrind_threads.sh   (about 30 s each under valgrind)
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
bin=$(cargo test --test threads --no-run --message-format=json 2>/dev/null \
  | grep -o '"executable":"[^"]*threads-[^"]*"' | tail -1 | cut -d'"' -f4)
[ -n "$bin" ] || { echo "could not build tests/threads.rs"; exit 1; }
work=$(mktemp -d /tmp/softgl-races.XXXXXX)
for tool in helgrind drd; do
  SOFTGL_THREADS=1 valgrind --tool=$tool --log-file="$work/$tool.log" "$bin" --test-threads=1 \
    >"$work/$tool.out" 2>&1 || { echo "$tool: the test failed (log $work/$tool.log)"; exit 1; }
  echo "== $tool: $(grep -o 'ERROR SUMMARY: [0-9]* errors from [0-9]* contexts' "$work/$tool.log")"
  python3 "$repo/scripts/race_triage.py" "$work/$tool.log" --pairs
done
echo "logs in $work"
