#!/bin/sh
# `meson install` into a scratch root, then build a legacy OSMesa program
# against the installed headers and library the way a user would, with
# pkg-config, and run it (it checks its own picture); the same linked
# statically; and one that writes a PNG through the installed image module.
# Also checks that the compiler took hgl's GL/gl.h, not the system's.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR [EXTRA_CFLAGS]
set -eu
build=$1
src=$2
extra=${3:-}
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT

meson install -C "$build" --destdir "$root" --no-rebuild --quiet >/dev/null
pc=$(find "$root" -name hgl.pc | head -n 1)
[ -n "$pc" ] || { echo "no hgl.pc installed"; echo "0 passed, 1 failed"; exit 1; }
export PKG_CONFIG_SYSROOT_DIR="$root" PKG_CONFIG_PATH="$(dirname "$pc")"
flags=$(pkg-config --cflags --libs hgl)
libdir=$(pkg-config --variable=libdir hgl)

cc -std=c99 -Wall -Werror $extra -o "$root/osdemo" "$src/tests/build/legacy_osdemo.c" $flags
cc -std=c99 -M "$src/tests/build/legacy_osdemo.c" $(pkg-config --cflags hgl) > "$root/deps"
if ! grep -q "$root.*/GL/gl.h" "$root/deps"; then
    echo "the program did not compile against hgl's installed GL/gl.h:"; cat "$root/deps"
    echo "0 passed, 1 failed"; exit 1
fi
LD_LIBRARY_PATH="$libdir" "$root/osdemo" "$root/out.ppm"
head -c 2 "$root/out.ppm" | grep -q P6
# The same program linked statically against libhgl.a (no OpenImageIO, no
# C++: picture files are a module loaded at first use).
cc -std=c99 $extra -o "$root/osdemo-static" "$src/tests/build/legacy_osdemo.c" \
    $(pkg-config --cflags hgl) "$libdir/libhgl.a" -ldl -lm -lpthread
"$root/osdemo-static"
# A picture written through the installed library finds the installed image
# module (libdir/hgl/libhgl-io.so) with nothing in the environment.
if [ ! -f "$libdir/hgl/libhgl-io.so" ]; then
    echo "no libhgl-io.so in $libdir/hgl"; echo "2 passed, 1 failed"; exit 1
fi
cc -std=c99 -Wall -Werror $extra -o "$root/shot" "$src/tests/build/installed_shot.c" $flags
env -u HGL_IO_MODULE LD_LIBRARY_PATH="$libdir" "$root/shot" "$root/shot.png"
head -c 4 "$root/shot.png" | grep -q PNG
echo "3 passed, 0 failed"
