#!/usr/bin/env bash
# cmake --install puts a working shutter, its image plug-in, its example scenes and its licence
# in a prefix.
# Usage: install_test.sh BUILD_DIR
set -euo pipefail
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$1" --prefix "$prefix" >/dev/null
"$prefix/bin/shutter" render "$prefix/share/shutter/scenes/wagon_wheel.toml" \
  --resolution 32x18 --frames 0 -q -o "$prefix/frame_%04d.exr"
test -s "$prefix/frame_0000.exr"
# The image plug-in the EXR went through, where the installed layout has it.
test -s "$prefix/lib/shutter/libshutter_oiio.so"
test -s "$prefix/share/doc/shutter/LICENSE"
echo "installed to a prefix, and the installed shutter rendered an installed scene"
