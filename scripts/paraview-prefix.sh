#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Makes a private ParaView 5.11 prefix next to Debian's VTK 9.1, for building and testing the
# ParaView plugin (ParaView/).
#
#   scripts/paraview-prefix.sh DIR     # prints DIR's ParaView_DIR; exit 3 when not possible
#
# Debian's python3-paraview conflicts with python3-vtk9 (which libvtk9-dev needs), and without
# it find_package(ParaView) fails and pvbatch cannot import paraview.  So its package is
# unpacked into DIR, and DIR is made a prefix of links to /usr with the unpacked files in
# place of the missing ones: /usr keeps VTK 9.1 untouched.  CMake's package files are copied
# (not linked), or they would resolve to /usr and look for the Python files there.
set -euo pipefail
prefix=${1:?usage: paraview-prefix.sh DIR}
arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
config=/usr/lib/$arch/cmake/paraview-5.11
stamp="$prefix/.complete"

if [ -f "$stamp" ]; then
  echo "$prefix/lib/$arch/cmake/paraview-5.11"
  exit 0
fi
if [ ! -d "$config" ]; then
  echo "paraview-prefix: $config not found (Debian packages paraview paraview-dev)" >&2
  exit 3
fi

rm -rf "$prefix"
mkdir -p "$prefix/deb"
(cd "$prefix/deb" && apt-get download python3-paraview >/dev/null 2>&1) || {
  echo "paraview-prefix: could not download python3-paraview" >&2
  exit 3
}
unpacked="$prefix/python3-paraview"
dpkg -x "$prefix"/deb/python3-paraview_*.deb "$unpacked"
rm -rf "$prefix/deb"

mkdir -p "$prefix/lib/$arch/cmake" "$prefix/lib/$arch/vtk/hierarchy" "$prefix/lib/python3" \
  "$prefix/bin"
ln -s /usr/include "$prefix/include"
# One ln for the few thousand entries; cmake/ and vtk/ are made of their own below.
find /usr/lib/"$arch" -mindepth 1 -maxdepth 1 ! -name cmake ! -name vtk \
  -exec ln -s -t "$prefix/lib/$arch/" {} +
cp -r "$config" "$prefix/lib/$arch/cmake/"
find /usr/lib/"$arch"/vtk/hierarchy -mindepth 1 -maxdepth 1 \
  -exec ln -s -t "$prefix/lib/$arch/vtk/hierarchy/" {} +
ln -s "$unpacked/usr/lib/$arch/vtk/hierarchy/ParaView" "$prefix/lib/$arch/vtk/hierarchy/ParaView"
ln -s "$unpacked/usr/lib/python3/dist-packages" "$prefix/lib/python3/dist-packages"
for tool in /usr/bin/*pv5.11 /usr/bin/pv* /usr/bin/paraview* "$unpacked"/usr/bin/*; do
  [ -e "$tool" ] && ln -sf "$tool" "$prefix/bin/"
done
touch "$stamp"
echo "$prefix/lib/$arch/cmake/paraview-5.11"
