#!/bin/sh
# MuJoCo's frame time on llvmpipe and on softgl, side by side, at the five
# configurations of issue 14. Usage: scripts/mujoco_frames.sh NAMES_DIR [FRAMES]
# (NAMES_DIR: a folder of softgl's library names, scripts/install.sh --names-only).
names=$1; frames=${2:-20}
here=$(dirname "$0")
mesa=/usr/lib/x86_64-linux-gnu/libOSMesa.so.8
printf '| configuration | llvmpipe ms | softgl ms | ratio |\n|---|---:|---:|---:|\n'
while read -r label w h ss ms sh; do
  l=$(MUJOCO_GL=osmesa PYOPENGL_OSMESA_LIBRARY=$mesa python3 "$here/mujoco_frames.py" "$w" "$h" "$ss" "$ms" "$sh" "$frames" | cut -d' ' -f1)
  s=$(MUJOCO_GL=osmesa LD_LIBRARY_PATH=$names PYOPENGL_OSMESA_LIBRARY=$names/libOSMesa.so.8 python3 "$here/mujoco_frames.py" "$w" "$h" "$ss" "$ms" "$sh" "$frames" | cut -d' ' -f1)
  printf "| %s | %s | %s | %s |\n" "$(echo "$label" | tr _ " ")" "$l" "$s" "$(echo "$s $l" | awk '{printf "%.2f", $1/$2}')"
done <<'CONF'
320×240,_shadowsize_4096,_offsamples_4 320 240 4096 4 1
320×240,_shadowsize_1024,_offsamples_4 320 240 1024 4 1
320×240,_shadowsize_1024,_offsamples_0 320 240 1024 0 1
320×240,_no_shadows,_offsamples_0 320 240 1024 0 0
1280×720,_shadowsize_4096,_offsamples_4 1280 720 4096 4 1
CONF
