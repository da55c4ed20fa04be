#!/bin/bash
# A/B frame times of bench.c's texturing scenes (tx_*) on several libraries, side by side:
#   scripts/tx_ab.sh BENCH FRAMES LIB_DIR... [mesa]
# BENCH: examples/bench/bench.c compiled against Mesa's libs, e.g.
#   cc -O2 -o /tmp/txbench examples/bench/bench.c -Iinclude -lOSMesa -lGLU -lGL -lm
# LIB_DIR: a names folder (scripts/install.sh --names-only DIR LIB); "mesa" runs Mesa's
# OSMesa (llvmpipe). Each cell: the median frame after the first, ms, 2 threads.
# A benchmark, not a test: run it on a quiet machine and compare ratios.
bench=$1; frames=$2; shift 2
scenes="tx_dot3:1024:768:1 tx_cubemap:1024:768:0 tx_shadow:1024:768:0 tx_volume:256:256:128 tx_wrap:1024:768:0 tx_wrap:1024:768:1 tx_wrap:1024:768:2 tx_multitex:1024:768:0 tx_tris:1024:1024:200000 tx_floor:1024:768:0 tx_displace:1024:768:0 tx_sphere:1024:768:0 tx_fill:1024:768:0 tx_fill:1024:768:1 tx_text_alpha:1024:768:0"
out=$(mktemp -d)
printf "%-22s" scene; for l in "$@"; do printf "%12s" "$(basename "$l")"; done; echo
for sc in $scenes; do
  IFS=: read -r name w h p <<< "$sc"
  printf "%-22s" "$name/$p"
  for l in "$@"; do
    if [ "$l" = mesa ]; then env=(LP_NUM_THREADS=2); else env=(LD_LIBRARY_PATH="$l" SOFTGL_THREADS=2); fi
    ms=$(env "${env[@]}" "$bench" "$name" "$frames" "$w" "$h" "$p" "$out/frame.ppm" 2>/dev/null |
      awk '/^frame/{print $2}' | tail -n +2 | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
    printf "%12s" "$ms"
  done; echo
done
rm -rf "$out"
