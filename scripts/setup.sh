#!/usr/bin/env bash
# Installs every system dependency of gcasp from Debian 12's packages.
# Idempotent: when everything is present it only checks and exits (a second or two).
# Usage: scripts/setup.sh [--tests]   (as root, or with sudo available)
#   --tests  also what the test suite runs against: headless Chromium and python3 (the report's browser test)
#            and a one-node Slurm (slurm-wlm, munge; started by scripts/start_slurm.sh), and clang 14 with
#            libFuzzer and the sanitizer runtimes (scripts/run_fuzzers.sh; llvm-14: llvm-symbolizer for reports)
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git ca-certificates
  # libraries
  libeigen3-dev          # linear algebra, Umeyama
  libopencv-dev          # image I/O and morphology
  libpcl-dev             # kd-trees, filters, PLY
  libcgal-dev            # mesh checks
  libembree-dev          # ray casting (Embree 3)
  libosmesa6-dev         # off-screen OpenGL
  libassimp-dev          # mesh import/export
  libtorch-dev           # networks
  libopenblas0-openmp    # BLAS for libtorch (the pthread variant is ~35x slower here)
  libgoogle-glog-dev     # logging and invariant checks
  libssl-dev             # SHA-256 of model weights
  nlohmann-json3-dev     # JSON
  libcli11-dev           # command line
  libgtest-dev libgmock-dev  # tests
)
# Node.js and npm run the Khronos glTF validator (npm package gltf-validator);
# a machine that already has them (e.g. from NodeSource) keeps its own.
if ! command -v npm >/dev/null; then packages+=(nodejs npm); fi
if [[ "${1:-}" == "--tests" ]]; then
  packages+=(python3 chromium slurm-wlm munge clang-14 libclang-rt-14-dev llvm-14)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# libtorch must use the OpenMP OpenBLAS: make it the selected alternative.
if command -v update-alternatives >/dev/null; then
  for alt in libblas.so.3-x86_64-linux-gnu liblapack.so.3-x86_64-linux-gnu; do
    target=$(update-alternatives --list "$alt" 2>/dev/null | grep openblas-openmp | head -1 || true)
    current=$(update-alternatives --query "$alt" 2>/dev/null | awk '/^Value:/ {print $2}')
    if [[ -n "$target" && "$current" != "$target" ]]; then
      SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
      $SUDO update-alternatives --set "$alt" "$target"
    fi
  done
fi
echo "setup: all ${#packages[@]} packages present"
