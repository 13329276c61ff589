#!/usr/bin/env bash
# Installs the Debian 12 packages footnav builds with, only those that are missing (the Python
# module's too, for Debian's python3: pybind11, numpy and pytest; venv, setuptools, wheel and
# build for `pip install .` and its test, with ccache, which that build uses, for its reruns;
# Dask, distributed and pandas for footnav.cohort; see docs/python.md).
# Usage: scripts/install-deps.sh [--cross] [--browser] [extra-package ...]
#   --cross: also the Cortex-M3 tools (cross compiler, newlib, qemu) of `make size` and
#   `make firmware-test`, and socat for driving `footnav stream` by hand.
#   --browser: also Chromium, for the report's headless-browser test and the screenshot script
#   (the test skips without it).
# `make test` passes both flags, so that no test skips for want of a tool; `make demo` neither.
set -euo pipefail
cross=()
browser=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cross) cross=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm socat) ;;
    --browser) browser=(chromium fonts-dejavu-core) ;;
    *) break ;;
  esac
  shift
done
packages=(build-essential cmake pkg-config libeigen3-dev libfmt-dev nlohmann-json3-dev
  libcli11-dev libmatio-dev libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-venv python3-setuptools python3-wheel python3-pybind11 python3-build ccache
  python3-dask python3-distributed python3-pandas "${cross[@]}" "${browser[@]}" "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "footnav: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
