#!/usr/bin/env bash
# Installs nodlab's build and test dependencies from Debian 12's archive. Idempotent: when every
# package is already installed it does nothing and makes no network call.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libembree-dev libeigen3-dev libpcl-dev liboctomap-dev libnanoflann-dev
  libglfw3-dev libosmesa6-dev libstb-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtinyxml2-dev zlib1g-dev
  catch2
  gnuplot-nox chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -o DPkg::Lock::Timeout=600
apt-get install -y --no-install-recommends -o DPkg::Lock::Timeout=600 "${missing[@]}"
