#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# The pip package's tests, as a user gets it: a wheel built from the checkout, installed into
# a virtual environment with PyPI's vtk (and numpy, PyVista), then the tests run there.
#
#   run.sh wheel SOURCE BUILD       # builds the wheel (BUILD/pip/wheels) and writes the C++
#                                   # modules' results for compare_front_ends.py
#   run.sh test SOURCE BUILD NAME SPEC
#                                   # a venv BUILD/pip/venv-NAME with pip's vtk SPEC (e.g.
#                                   # "vtk==9.3.1", "vtk>=9.7,<9.8" for the newest 9.7.x),
#                                   # the wheel, and every test
#
# Everything is kept under BUILD/pip (venvs, pip's download cache, the wheel's CMake build),
# so a second run downloads and compiles nothing new.  Where the package registry cannot be
# reached, the step prints "SKIPPED: <reason>" (ctest reports the test as skipped).
set -uo pipefail

step=$1 source=$2 build=$3
pip_dir=$build/pip
export PIP_CACHE_DIR=$pip_dir/pip-cache PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1
# Debian's python3 (the one python3-venv serves), never another one earlier on PATH.
python=/usr/bin/python3
mkdir -p "$pip_dir"

skip() {
  echo "SKIPPED: $*"
  exit 0
}

# A venv at $1 with the packages $2...; false (and a message) when pip cannot get them.
make_venv() {
  local venv=$1
  shift
  if [ ! -x "$venv/bin/python" ]; then
    "$python" -m venv "$venv" || return 1
  fi
  "$venv/bin/pip" install -q "$@"
}

if [ "$step" = wheel ]; then
  if ! make_venv "$pip_dir/build-venv" "scikit-build-core>=0.10" "nanobind>=2.0"; then
    skip "the package registry cannot be reached: no scikit-build-core or nanobind"
  fi
  rm -rf "$pip_dir/wheels"
  # No build isolation: the build venv has the build requirements; the CMake build folder
  # is kept, so an unchanged core is not compiled again.
  "$pip_dir/build-venv/bin/pip" wheel "$source" --no-build-isolation --no-deps -q \
    -w "$pip_dir/wheels" --config-settings "build-dir=$pip_dir/wheel-build" || exit 1
  ls "$pip_dir"/wheels/vtkobscurance-*.whl || exit 1
  # The C++ modules' results for the same cases (Debian's python, the build's package).
  PYTHONPATH=$PYTHONPATH_VTK "$python" "$source/Testing/Pip/compare_front_ends.py" \
    --write "$pip_dir/reference" ${OBSCURANCE_DATA_DIR:+--data "$OBSCURANCE_DATA_DIR"} || exit 1
  exit 0
fi

if [ "$step" != test ]; then
  echo "usage: run.sh wheel SOURCE BUILD | run.sh test SOURCE BUILD NAME SPEC" >&2
  exit 2
fi
name=$4 spec=$5
wheel=$(ls "$pip_dir"/wheels/vtkobscurance-*.whl 2>/dev/null | head -1)
[ -n "$wheel" ] || skip "no wheel (the 'pip: wheel' test was skipped or failed)"
venv=$pip_dir/venv-$name
if ! make_venv "$venv" "$spec" numpy; then
  skip "the package registry cannot be reached: no $spec"
fi
# PyVista where it installs with this vtk (its tests skip themselves without it).
"$venv/bin/pip" install -q pyvista "$spec" || echo "note: pyvista does not install with $spec"
"$venv/bin/pip" install -q --force-reinstall --no-deps "$wheel" || exit 1
"$venv/bin/python" -c "import vtkmodules, vtkobscurance; print('vtk', vtkmodules.__version__, \
'vtkobscurance', vtkobscurance.__version__, 'from', vtkobscurance.__file__)" || exit 1

version=$(sed -n 's/^version = "\(.*\)"/\1/p' "$source/pyproject.toml")
status=0
run() {
  echo "--- $*"
  # From a folder outside the checkout: the installed package, not Python/vtkobscurance.
  # A script that skips itself must not make ctest skip the whole test: "skipped:" here.
  (cd "$pip_dir" && "$venv/bin/python" "$@" 2>&1 | sed -u 's/SKIPPED:/skipped:/')
  local rc=$?
  if [ $rc -eq 77 ]; then
    echo "note: $* skipped itself (see its message)"
  elif [ $rc -ne 0 ]; then
    echo "FAILED: $*"
    status=1
  fi
}
run "$source/Testing/Python/TestPythonPackage.py" --front-end pip --version "$version" \
  --readme "$source/README.md"
run "$source/Testing/Pip/test_numpy_api.py"
run "$source/Testing/Pip/compare_front_ends.py" --check "$pip_dir/reference" \
  ${OBSCURANCE_DATA_DIR:+--data "$OBSCURANCE_DATA_DIR"}
for test in test_saliency.py test_shading.py test_pyvista.py; do
  [ -f "$source/Testing/Pip/$test" ] && run "$source/Testing/Pip/$test"
done
# The PyVista example (docs/python.md's picture), on its small synthetic head.
if "$venv/bin/python" -c "import pyvista" 2>/dev/null; then
  rm -f "$pip_dir/example-$name.png"
  run "$source/Examples/Python/pyvista_obscurance.py" --size 48 --directions 12 \
    --window 400 200 --output "$pip_dir/example-$name.png"
  [ -s "$pip_dir/example-$name.png" ] || { echo "FAILED: the example wrote no picture"; status=1; }
fi
exit $status
