#!/usr/bin/env bash
# cmake --install puts a working shutter, its image and video plug-ins, its example scenes and
# its licence in a prefix.
# Usage: install_test.sh BUILD_DIR
set -euo pipefail
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$1" --prefix "$prefix" >/dev/null
"$prefix/bin/shutter" render "$prefix/share/shutter/scenes/wagon_wheel.toml" \
  --resolution 32x18 --frames 0 -q -o "$prefix/frame_%04d.exr"
test -s "$prefix/frame_0000.exr"
"$prefix/bin/shutter" render "$prefix/share/shutter/scenes/wagon_wheel.toml" \
  --resolution 32x18 --frames 0-2 -q -o "$prefix/wheel.mkv"
test -s "$prefix/wheel.mkv"
# The plug-ins, where the installed layout has them: the video went through the libav one.
test -s "$prefix/lib/shutter/libshutter_oiio.so"
test -s "$prefix/lib/shutter/libshutter_libav.so"
test -s "$prefix/share/doc/shutter/LICENSE"
echo "installed to a prefix, and the installed shutter rendered an installed scene to EXR and video"
