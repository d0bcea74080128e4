#!/usr/bin/env bash
# Installs pathlab's build and test dependencies from Debian 12 packages. Idempotent: when every
# package is already present it does nothing (no apt-get update, no network).
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config
  libembree-dev libtbb-dev libopenexr-dev libimath-dev libstb-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libboost-dev
  clang-14 libclang-rt-14-dev
  python3 chromium
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"
