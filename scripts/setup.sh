#!/usr/bin/env bash
# Installs the Debian packages dyngen needs (only those missing), then configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}

packages=(build-essential cmake pkg-config libginac-dev libeigen3-dev libfmt-dev libtomlplusplus-dev
          libcli11-dev libssl-dev liborocos-kdl-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
          liburdfdom-dev gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
          qemu-system-arm)
bash scripts/install_missing.sh "${packages[@]}"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DDYNGEN_BUILD_TESTS=ON -DDYNGEN_BUILD_BENCH=ON
cmake --build "$build_dir" -j "$(nproc)"
