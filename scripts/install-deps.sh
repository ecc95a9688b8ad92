#!/usr/bin/env bash
# Installs, from Debian's archive with apt-get, every package farlab needs to build, test and run.
# Fast when all of them are already installed: then it only asks dpkg.
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build g++ pkg-config
  # the fuzz build (scripts/fuzz): clang with its libFuzzer and sanitizer runtimes
  clang libclang-rt-dev
  # libraries
  libfmt-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libabsl-dev libsleef-dev
  # window and rendering
  libimgui-dev libstb-dev libglfw3-dev libosmesa6-dev libgl-dev
  # figure text (DejaVu Sans, read by render/fonts.cpp)
  fonts-dejavu-core
  # video, virtual display and screenshots (tests, recordings)
  ffmpeg xvfb xdotool x11-apps x11-utils imagemagick
  # experiments over MPI
  libopenmpi-dev openmpi-bin
  # the Python module (python/) and its tests, for Debian's /usr/bin/python3
  python3-dev python3-pybind11 python3-numpy python3-pytest
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [[ $status == installed ]] || missing+=("$package")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || {
    echo "install-deps: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  }
  sudo=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
# Recommends stay on (apt's default): the machines the lab is developed and tested on have them, so
# a fresh one should too.
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q </dev/null
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" </dev/null
echo "install-deps: done"
