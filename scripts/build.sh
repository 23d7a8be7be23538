#!/usr/bin/env bash
# Configures (once) and builds nodlab into build/: Release with assertions on. Fast when nothing
# changed.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build
