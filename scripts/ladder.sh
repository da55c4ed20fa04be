#!/bin/sh
# The callgrind ladder (issue 6): instructions per pixel of each fragment-pipeline
# rung of examples/bench/ladder.c, for one or more builds of libsoftgl.so.
#
#   scripts/ladder.sh [LABEL=LIB ...]      (default: after=target/release/libsoftgl.so)
#
# e.g.  scripts/ladder.sh before=/tmp/main/libsoftgl.so after=target/release/libsoftgl.so
#
# Each rung runs twice under valgrind --tool=callgrind with SOFTGL_THREADS=1: drawing
# 4 full-screen quads of 256x256 pixels, and with every pixel scissored away (the same
# setup and primitive work, no fragments). The difference over 4*256*256 pixels is the
# rung's instructions per pixel; the delta is against the rung before. Prints markdown.
set -eu
cd "$(dirname "$0")/.."
[ $# -gt 0 ] || set -- after=target/release/libsoftgl.so
work=${TMPDIR:-/tmp}/softgl-ladder.$$
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
PIXELS=$((4 * 256 * 256))
NAMES="flat fill|+ smooth colour|+ depth test|+ nearest texture|+ bilinear|+ trilinear mipmap|+ blending|+ fog"

labels=""
n=0
for arg in "$@"; do
    label=${arg%%=*}
    lib=$(readlink -f "${arg#*=}")
    n=$((n + 1))
    d="$work/$n"
    mkdir -p "$d"
    for name in libOSMesa.so.8 libOSMesa.so libGL.so.1 libGLU.so.1 libsoftgl.so.1; do
        ln -sf "$lib" "$d/$name"
    done
    cc -O2 -Iinclude examples/bench/ladder.c -L"$d" -lOSMesa -o "$d/ladder"
    for rung in 0 1 2 3 4 5 6 7; do
        for px in 0 1; do
            SOFTGL_THREADS=1 LD_LIBRARY_PATH="$d" valgrind --tool=callgrind \
                --callgrind-out-file="$d/cg.$rung.$px" "$d/ladder" $rung $px \
                >"$d/out.$rung.$px" 2>"$d/err.$rung.$px"
            grep '^summary:' "$d/cg.$rung.$px" | awk '{print $2}' >"$d/ir.$rung.$px"
        done
        awk -v a="$(cat "$d/ir.$rung.1")" -v b="$(cat "$d/ir.$rung.0")" -v p=$PIXELS \
            'BEGIN { printf "%.1f\n", (a - b) / p }' >"$d/ipp.$rung"
    done
    labels="$labels $label"
done

printf '| rung |'
for l in $labels; do printf ' %s: instr/pixel | %s: delta |' "$l" "$l"; done
printf '\n|---|'
for l in $labels; do printf -- '---:|---:|'; done
printf '\n'
for rung in 0 1 2 3 4 5 6 7; do
    name=$(echo "$NAMES" | cut -d'|' -f$((rung + 1)))
    printf '| %d %s |' $rung "$name"
    i=0
    for l in $labels; do
        i=$((i + 1))
        v=$(cat "$work/$i/ipp.$rung")
        if [ $rung -eq 0 ]; then
            dlt="—"
        else
            dlt=$(awk -v a="$v" -v b="$(cat "$work/$i/ipp.$((rung - 1))")" 'BEGIN { printf "%+.1f", a - b }')
        fi
        printf ' %s | %s |' "$v" "$dlt"
    done
    printf '\n'
done
# The images of the last build named, one checksum per rung, to compare builds by.
if [ "$n" -gt 1 ]; then
    printf '\nChecksums (1 = same image as %s):' "$(echo $labels | cut -d' ' -f1)"
    for rung in 0 1 2 3 4 5 6 7; do
        same=1
        i=1
        while [ $i -le $n ]; do
            cmp -s "$work/1/out.$rung.1" "$work/$i/out.$rung.1" || same=0
            i=$((i + 1))
        done
        printf ' %d:%d' $rung $same
    done
    printf '\n'
fi
