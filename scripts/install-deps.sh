#!/usr/bin/env bash
# Installs everything viscodea needs to build, test and benchmark, from
# Debian's packages. Run as root (CI does), or it uses sudo.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake pkg-config git ca-certificates \
  libsundials-dev libgsl-dev \
  libplplot-dev plplot-driver-cairo \
  libcjson-dev \
  libopenmpi-dev openmpi-bin \
  python3 python3-numpy python3-scipy python3-pytest python3-matplotlib \
  python3-pandas python3-pip python3-venv python3-wheel python3-setuptools python3-nbclient python3-nbformat \
  python3-ipykernel \
  doxygen valgrind clang libclang-rt-14-dev clang-format
