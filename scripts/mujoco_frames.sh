#!/bin/sh
# MuJoCo's frame on llvmpipe and on softgl, side by side, at the five configurations of
# issue 14: c_tests/mujoco_scene.py's scene and tests/mujoco.rs's camera, steady frames
# after 5 of warm-up, the two libraries alternating per configuration.
# Usage: scripts/mujoco_frames.sh NAMES_DIR [FRAMES]
# (NAMES_DIR: softgl's library names, e.g. scripts/install.sh --names-only DIR).
# Wall-clock medians, and CPU ms a frame (all threads of the process), which is what
# to compare when other work shares the machine.
names=$1; frames=${2:-20}
here=$(dirname "$0")
mesa=/usr/lib/x86_64-linux-gnu/libOSMesa.so.8
printf '| configuration | llvmpipe ms | softgl ms | ratio | llvmpipe CPU ms | softgl CPU ms | CPU ratio |\n'
printf '|---|---:|---:|---:|---:|---:|---:|\n'
while read -r label w h ss ms sh; do
  l=$(MUJOCO_GL=osmesa PYOPENGL_OSMESA_LIBRARY=$mesa python3 "$here/mujoco_frames.py" "$w" "$h" "$ss" "$ms" "$sh" "$frames")
  s=$(MUJOCO_GL=osmesa LD_LIBRARY_PATH=$names PYOPENGL_OSMESA_LIBRARY=$names/libOSMesa.so.8 python3 "$here/mujoco_frames.py" "$w" "$h" "$ss" "$ms" "$sh" "$frames")
  echo "$label $l $s" | tr _ ' ' | awk '{n=NF; lw=$(n-7); lc=$(n-4); sw=$(n-3); sc=$n; $(n-7)=$(n-6)=$(n-5)=$(n-4)=$(n-3)=$(n-2)=$(n-1)=$n=""; sub(/ +$/, ""); printf "| %s | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f |\n", $0, lw, sw, sw/lw, lc, sc, sc/lc}'
done <<'CONF'
320×240,_shadowsize_4096,_offsamples_4_(defaults) 320 240 4096 4 1
320×240,_shadowsize_1024,_offsamples_4 320 240 1024 4 1
320×240,_shadowsize_1024,_offsamples_0 320 240 1024 0 1
320×240,_no_shadows,_offsamples_0 320 240 1024 0 0
1280×720,_defaults 1280 720 4096 4 1
CONF
