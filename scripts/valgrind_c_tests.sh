#!/bin/sh
# Runs C test programs (examples/*.c) against softgl under valgrind memcheck:
# no invalid access and no definite leak, or the script fails.
# Usage: scripts/valgrind_c_tests.sh [LIB] [PROGRAM...]
#   LIB defaults to target/release/libsoftgl.so; PROGRAMs (names without .c) to all.
set -u
repo=$(cd "$(dirname "$0")/.." && pwd)
lib=$(realpath "${1:-$repo/target/release/libsoftgl.so}")
[ $# -gt 0 ] && shift
work=$(mktemp -d /tmp/softgl-memcheck.XXXXXX)
mkdir -p "$work/names"
for n in libsoftgl.so.1 libOSMesa.so.8 libOSMesa.so libGL.so.1 libGL.so libGLU.so.1 libGLU.so; do
  ln -sf "$lib" "$work/names/$n"
done
if [ $# -gt 0 ]; then progs="$*"; else progs=$(cd "$repo/examples" && ls *.c | sed 's/\.c$//'); fi
fail=0
for p in $progs; do
  cc -O1 -g -I"$repo/include" -I"$repo/examples" "$repo/examples/$p.c" -o "$work/$p" \
     -L"$work/names" -lOSMesa -lGLU -lGL -lm -Wl,-rpath,"$work/names" 2>"$work/$p.cc" \
     || { echo "$p: compile failed"; cat "$work/$p.cc"; fail=1; continue; }
  SOFTGL_THREADS=1 valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite --log-file="$work/$p.vg" "$work/$p" "$work/$p.ppm" >/dev/null 2>&1
  rc=$?
  errs=$(grep -o 'ERROR SUMMARY: [0-9]*' "$work/$p.vg" | grep -o '[0-9]*$')
  lost=$(grep -o 'definitely lost: [0-9,]* bytes' "$work/$p.vg" | grep -o '[0-9,]* bytes' || echo "0 bytes")
  if [ $rc -eq 0 ]; then echo "$p: ok (errors $errs, definitely lost $lost)"
  else echo "$p: FAILED (exit $rc, errors $errs, definitely lost $lost; log $work/$p.vg)"; fail=1; fi
done
[ $fail -eq 0 ] && rm -rf "$work"
exit $fail
