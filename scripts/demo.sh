#!/usr/bin/env bash
# Installs what is needed, builds, and flies the default scenario (scenarios/indoor_loop.yaml);
# the run's files land in runs/indoor_loop/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/bin/nodlab run "$@"
