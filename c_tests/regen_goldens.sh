#!/bin/sh
# Regenerate the C tests' goldens from Mesa.
#
# Builds every examples/*.c against Mesa's OSMesa and GLU (pkg-config osmesa glu),
# renders it with GALLIUM_DRIVER=llvmpipe (-> c_tests/goldens/<name>.png) and with
# softpipe, and writes the llvmpipe-vs-softpipe spread into c_tests/manifest.txt,
# keeping its thresholds and whys (a new program gets thresholds at the spread).
# The image work is done by tests/c_tests.rs; this only sets it off.
#
# Needs: apt-get install -y libosmesa6-dev libglu1-mesa-dev pkg-config gcc
# Usage: c_tests/regen_goldens.sh [--release]
set -eu
cd "$(dirname "$0")/.."
if ! pkg-config --exists osmesa glu; then
    echo "regen_goldens: Mesa's OSMesa and GLU are not installed (pkg-config osmesa glu)." >&2
    echo "  apt-get install -y libosmesa6-dev libglu1-mesa-dev" >&2
    exit 1
fi
echo "regen_goldens: Mesa $(pkg-config --modversion osmesa) (osmesa.pc), $(cc --version | head -n 1)"
SOFTGL_REGEN_GOLDENS=1 cargo test "$@" --test c_tests -- --exact regenerate_goldens --nocapture
git --no-pager diff --stat -- c_tests/ 2>/dev/null || true
