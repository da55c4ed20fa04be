#!/bin/sh
# Installs softgl so that C programs find it under every name Mesa's libraries have.
#
# Usage:
#   scripts/install.sh [--no-build] [--lib FILE] [--force] [PREFIX]
#       Runs `cargo build --release` (a no-op when the build is fresh; skipped with --no-build
#       or when cargo is not on PATH and the library already exists), then installs into
#       PREFIX (default /usr/local):
#         PREFIX/lib/libsoftgl.so.1          the library: FILE (--lib implies --no-build),
#                                            by default target/release/libsoftgl.so
#         PREFIX/lib/libsoftgl.so, libOSMesa.so.8, libOSMesa.so, libGL.so.1, libGL.so,
#                    libGLU.so.1, libGLU.so, libEGL.so.1, libEGL.so, libOpenGL.so.0,
#                    libOpenGL.so, libGLESv1_CM.so.1,
#                    libGLESv1_CM.so         symlinks to libsoftgl.so.1, all in the same folder, so
#                                            every name is one file and the loader maps one object
#         PREFIX/lib/libGLX_softgl.so.0, libEGL_softgl.so.0
#                                            the glvnd vendor names (symlinks to libsoftgl.so.1):
#                                            __GLX_VENDOR_LIBRARY_NAME=softgl picks softgl's GLX
#         PREFIX/share/glvnd/egl_vendor.d/50_softgl.json
#                                            the EGL vendor file (library_path absolute), which
#                                            libglvnd reads when PREFIX/share is one of its data
#                                            dirs, or names by __EGL_VENDOR_LIBRARY_FILENAMES
#         PREFIX/include/GL/{gl,glext,glu,osmesa,glx}.h
#         PREFIX/lib/pkgconfig/{osmesa,gl,glu}.pc  (-lOSMesa, -lGL, -lGLU; glu requires gl)
#       An existing file under one of those names that is not already softgl's is left alone
#       and the install fails, unless --force is given.
#       DESTDIR, if set, is prepended to every path written (the .pc files still say PREFIX).
#       When run as root without DESTDIR for PREFIX /usr or /usr/local, ldconfig is run.
#
#   scripts/install.sh --names-only DIR [FILE]
#       Only makes DIR hold the library names above (libsoftgl.so.1 and the vendor names
#       included) and DIR/50_softgl.json naming DIR/libEGL_softgl.so.0, each name a symlink to the
#       absolute path of FILE (default target/release/libsoftgl.so, which must exist). Put DIR
#       first on LD_LIBRARY_PATH to run programs built against Mesa on softgl.
#
#   scripts/install.sh --vendor-only DIR [FILE]
#       Only makes DIR hold softgl's glvnd vendor libraries (libGLX_softgl.so.0,
#       libEGL_softgl.so.0, symlinks to FILE as above) and DIR/50_softgl.json, and no other
#       name: with DIR on LD_LIBRARY_PATH the system's libglvnd still provides libGL.so.1,
#       libEGL.so.1 and libOpenGL.so.0, and loads softgl only as the vendor a process picks
#       (__GLX_VENDOR_LIBRARY_NAME=softgl; __EGL_VENDOR_LIBRARY_FILENAMES=DIR/50_softgl.json).
#
# Environment: CARGO (default cargo), CARGO_TARGET_DIR (where the build is), DESTDIR.
set -eu

NAMES="libsoftgl.so libOSMesa.so.8 libOSMesa.so libGL.so.1 libGL.so libGLU.so.1 libGLU.so libEGL.so.1 libEGL.so libOpenGL.so.0 libOpenGL.so libGLESv1_CM.so.1 libGLESv1_CM.so"
VENDOR_NAMES="libGLX_softgl.so.0 libEGL_softgl.so.0"
HEADERS="gl.h glext.h glu.h osmesa.h glx.h"
PCS="osmesa gl glu"

here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
# Where cargo puts the build (it runs from $root, so a relative CARGO_TARGET_DIR is under it).
case ${CARGO_TARGET_DIR:-target} in
    /*) target=$CARGO_TARGET_DIR ;;
    *) target=$root/${CARGO_TARGET_DIR:-target} ;;
esac

die() {
    echo "install.sh: $*" >&2
    exit 1
}

abspath() {
    (cd "$(dirname "$1")" && echo "$(pwd)/$(basename "$1")")
}

# The EGL vendor file for a vendor library at $1 (an absolute path).
vendor_json() {
    printf '{\n    "file_format_version" : "1.0.0",\n    "ICD" : {\n        "library_path" : "%s"\n    }\n}\n' "$1"
}

if [ "${1:-}" = "--names-only" ] || [ "${1:-}" = "--vendor-only" ]; then
    if [ $# -lt 2 ] || [ $# -gt 3 ]; then
        die "usage: install.sh $1 DIR [FILE]"
    fi
    if [ "$1" = "--names-only" ]; then
        names="libsoftgl.so.1 $NAMES $VENDOR_NAMES"
    else
        names=$VENDOR_NAMES
    fi
    dir=$2
    lib=${3:-$target/release/libsoftgl.so}
    [ -f "$lib" ] || die "no library at $lib (run cargo build --release)"
    lib=$(abspath "$lib")
    mkdir -p "$dir"
    for name in $names; do
        ln -sfn "$lib" "$dir/$name"
    done
    vendor_json "$(cd "$dir" && pwd)/libEGL_softgl.so.0" >"$dir/50_softgl.json"
    echo "install.sh: $dir now names $lib as $names"
    exit 0
fi

build=1
force=0
lib=$target/release/libsoftgl.so
prefix=/usr/local
while [ $# -gt 0 ]; do
    case $1 in
        --no-build) build=0 ;;
        --force) force=1 ;;
        --lib)
            [ $# -ge 2 ] || die "--lib needs a FILE"
            lib=$2
            build=0
            shift
            ;;
        -h | --help)
            sed -n '2,/^set -eu/p' "$0" | sed '$d; s/^# \{0,1\}//'
            exit 0
            ;;
        -*) die "unknown option $1 (see --help)" ;;
        *) prefix=$1 ;;
    esac
    shift
done
case $prefix in
    /*) ;;
    *) die "PREFIX must be an absolute path, not $prefix" ;;
esac

if [ "$build" = 1 ]; then
    if command -v "${CARGO:-cargo}" >/dev/null 2>&1; then
        (cd "$root" && "${CARGO:-cargo}" build --release)
    elif [ -f "$lib" ]; then
        echo "install.sh: cargo not found; installing the existing $lib"
    else
        die "cargo not found and no library at $lib"
    fi
fi
[ -f "$lib" ] || die "no library at $lib"

destdir=${DESTDIR:-}
libdir=$destdir$prefix/lib
incdir=$destdir$prefix/include/GL
pcdir=$libdir/pkgconfig
mkdir -p "$libdir" "$incdir" "$pcdir"

# Refuse to replace another library (say Mesa's libGL.so.1) unless told to.
if [ "$force" = 0 ]; then
    for name in $NAMES $VENDOR_NAMES; do
        path=$libdir/$name
        if [ -e "$path" ] || [ -L "$path" ]; then
            [ -L "$path" ] && [ "$(readlink "$path")" = libsoftgl.so.1 ] && continue
            die "$path exists and is not softgl's; remove it or pass --force"
        fi
    done
fi

# Copy then rename, so running programs that mapped an older copy keep a valid file.
cp "$lib" "$libdir/.libsoftgl.so.1.new"
chmod 755 "$libdir/.libsoftgl.so.1.new"
mv -f "$libdir/.libsoftgl.so.1.new" "$libdir/libsoftgl.so.1"
for name in $NAMES $VENDOR_NAMES; do
    ln -sfn libsoftgl.so.1 "$libdir/$name"
done
vendordir=$destdir$prefix/share/glvnd/egl_vendor.d
mkdir -p "$vendordir"
vendor_json "$prefix/lib/libEGL_softgl.so.0" >"$vendordir/50_softgl.json"
chmod 644 "$vendordir/50_softgl.json"

for h in $HEADERS; do
    cp "$root/include/GL/$h" "$incdir/$h"
    chmod 644 "$incdir/$h"
done

version=$(sed -n 's/^version *= *"\(.*\)"/\1/p' "$root/Cargo.toml" | head -n 1)
for pc in $PCS; do
    sed -e "s|@PREFIX@|$prefix|g" -e "s|@VERSION@|$version|g" "$here/pkgconfig/$pc.pc.in" >"$pcdir/$pc.pc"
    chmod 644 "$pcdir/$pc.pc"
done

echo "install.sh: installed softgl $version into $destdir$prefix"
if [ -z "$destdir" ] && [ "$(id -u)" = 0 ] && { [ "$prefix" = /usr ] || [ "$prefix" = /usr/local ]; }; then
    if command -v ldconfig >/dev/null 2>&1; then
        ldconfig
    fi
else
    echo "install.sh: programs find it at run time with LD_LIBRARY_PATH=$prefix/lib (or -Wl,-rpath,$prefix/lib)"
fi
