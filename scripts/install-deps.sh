#!/usr/bin/env bash
# Installs every Debian package crossdyn needs, engines included.
# Idempotent: asks dpkg first and runs apt-get (update + install) only when
# something is missing, so a second run takes well under a second.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config git clang-format
  # libFuzzer targets (scripts/test.sh --fuzz): clang and its runtime libraries
  clang libclang-rt-14-dev
  # libraries crossdyn links
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libboost-dev libgtest-dev libgmock-dev libbenchmark-dev
  # engines
  libmujoco-dev libbullet-dev libbullet-extras-dev libode-dev
  libdart-dev libdart-external-ikfast-dev  # dart/dart.hpp needs ikfast too
  libsimbody-dev
  # report plots, the independent symbolic check, headless rendering check
  gnuplot-nox python3 python3-sympy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
