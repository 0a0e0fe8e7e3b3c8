#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian packages the project needs (only those missing), configures the build
# directory (only if not configured yet) and builds it with -j2.
#
#   scripts/setup.sh            # build directory: <repository>/build
#   OBSCURANCE_BUILD_DIR=/tmp/b scripts/setup.sh
#
# Quiet and about a second when everything is already there; works from any directory.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OBSCURANCE_BUILD_DIR:-$root/build}

packages=(
  cmake ninja-build g++
  libvtk9-dev python3-vtk9 vtk9
  libopenvdb-dev libboost-iostreams-dev python3-imath
  libglm-dev catch2
  clang-14 # the test 'build: Filters with clang' (Testing/CheckClang.cmake)
  clang-format-14 # the test 'style: C++ formatted as .clang-format says' (scripts/check_format.py)
  openmpi-bin libopenmpi-dev python3-mpi4py
  xvfb xauth libgl1-mesa-dri
  python3-numpy python3-matplotlib python3-scipy python3-pil # the gallery: tests
  libvtk-dicom-dev python3-vtk-dicom python3-venv libcli11-dev
)
# Only for the modes that need them: scripts/fuzz.sh (libFuzzer) and scripts/test.sh --valgrind.
case "${OBSCURANCE_SETUP_EXTRA:-}" in
  fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
  valgrind) packages+=(valgrind) ;;
esac

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$package")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null; then
      echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
      exit 1
    fi
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    "${missing[@]}" >/dev/null
fi

# scripts/test.sh --sanitize configures its own build folder.
if [ "${OBSCURANCE_SETUP_PACKAGES_ONLY:-0}" = 1 ]; then
  exit 0
fi

# The ParaView plugin: Debian's ParaView 5.11 beside VTK 9.1, through a private prefix for the
# part that conflicts with it (scripts/paraview-prefix.sh).  Where that cannot be had, the
# plugin is not built and its tests report themselves skipped, with the reason.
paraview_packages=(paraview paraview-dev)
paraview_missing=()
for package in "${paraview_packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [ "$status" = installed ] || paraview_missing+=("$package")
done
if [ ${#paraview_missing[@]} -gt 0 ] && [ "${OBSCURANCE_PARAVIEW_PLUGIN:-ON}" != OFF ]; then
  echo "setup: installing ${paraview_missing[*]} (for the ParaView plugin)"
  sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  { "${sudo[@]}" apt-get update -qq &&
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      --no-install-recommends "${paraview_missing[@]}" >/dev/null; } ||
    echo "setup: could not install ${paraview_missing[*]}: the ParaView plugin is skipped" >&2
fi
if [ "${OBSCURANCE_PARAVIEW_PLUGIN:-ON}" != OFF ] && [ ! -f "$build/paraview-prefix/.complete" ]; then
  "$root/scripts/paraview-prefix.sh" "$build/paraview-prefix" >/dev/null ||
    echo "setup: no ParaView prefix: the ParaView plugin is skipped" >&2
fi

# Pinned: another python3 earlier on PATH (a venv, a conda) cannot import Debian's vtkmodules.
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DPython3_EXECUTABLE=/usr/bin/python3 \
    "-DOBSCURANCE_PARAVIEW_PLUGIN=${OBSCURANCE_PARAVIEW_PLUGIN:-ON}"
fi
cmake --build "$build" -j2
