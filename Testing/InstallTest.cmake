# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Install test (cmake -P): installs BUILD_DIR into a fresh prefix under WORK_DIR, builds the
# consumer project CONSUMER_DIR against it with find_package(VTKObscurance), runs it, and
# imports the installed Python package with PYTHON.  Also checks that README's C++ block
# is an excerpt of the consumer's main.cxx, so the documented example is the tested one.
# Variables: BUILD_DIR WORK_DIR CONSUMER_DIR README GENERATOR CXX_COMPILER PYTHON
# PYTHON_DESTINATION.
cmake_minimum_required(VERSION 3.16)

function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message(STATUS "${what}:\n${out}")
  if (NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status})")
  endif ()
  set(run_output "${out}" PARENT_SCOPE)
endfunction ()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")

run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

# Every file the installed package configuration includes must have been installed.
file(GLOB config "${prefix}/*/cmake/VTKObscurance/VTKObscuranceConfig.cmake"
  "${prefix}/lib/*/cmake/VTKObscurance/VTKObscuranceConfig.cmake")
if (NOT config)
  message(FATAL_ERROR "no VTKObscuranceConfig.cmake under ${prefix}")
endif ()
get_filename_component(config_dir "${config}" DIRECTORY)
file(STRINGS "${config}" includes REGEX "^include\\(\"\\$\\{CMAKE_CURRENT_LIST_DIR\\}/")
foreach (line IN LISTS includes)
  string(REGEX REPLACE "^include\\(\"\\$\\{CMAKE_CURRENT_LIST_DIR\\}/([^\"]+)\".*" "\\1"
    file "${line}")
  if (NOT EXISTS "${config_dir}/${file}")
    message(FATAL_ERROR "${config} includes ${file}, which was not installed")
  endif ()
endforeach ()

# The installed command-line program runs from bin/ (finds the installed libraries).
run("run the installed obscurance program" "${prefix}/bin/obscurance" --phantom cube
  --phantom-size 12 --directions 12 --output "${WORK_DIR}/cube.vti")
if (NOT EXISTS "${WORK_DIR}/cube.vti")
  message(FATAL_ERROR "the installed obscurance program wrote no output")
endif ()

run("configure the consumer" "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer"
  -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_PREFIX_PATH=${prefix}")
run("build the consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
run("run the consumer" "${WORK_DIR}/consumer/consumer")
if (NOT run_output MATCHES "obscurance inside the cube 1, next to it 0\\.[0-9]+")
  message(FATAL_ERROR "unexpected consumer output")
endif ()

# The installed package alone (PYTHONPATH is only the prefix), running a filter.
run("import the installed Python package" "${CMAKE_COMMAND}" -E env
  "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
  "${PYTHON}" -c "import vtkobscurance
from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkImageData
assert vtkobscurance.__file__.startswith('${prefix}/'), vtkobscurance.__file__
image = vtkImageData()
image.SetDimensions(4, 4, 4)
image.AllocateScalars(VTK_FLOAT, 1)
image.GetPointData().GetScalars().Fill(2.0)
f = vtkobscurance.vtkImageObscurance()
f.SetInputData(image)
f.SetNumberOfDirections(12)
f.Update()
assert f.GetOutput().GetPointData().GetArray('Obscurance').GetRange() == (1.0, 1.0)
print('vtkobscurance', vtkobscurance.__version__, 'from', vtkobscurance.__file__)")

# The README's C++ example is an excerpt of Examples/Consumer/main.cxx, word for word (each
# line's indentation aside), so the documented code is the tested one.
file(READ "${CONSUMER_DIR}/main.cxx" main)
file(READ "${README}" readme)
string(FIND "${readme}" "```cpp\n" start)
if (start EQUAL -1)
  message(FATAL_ERROR "README.md has no ```cpp block")
endif ()
math(EXPR start "${start} + 7")
string(SUBSTRING "${readme}" ${start} -1 block)
string(FIND "${block}" "```" stop)
string(SUBSTRING "${block}" 0 ${stop} block)
string(REGEX REPLACE "(^|\n)[ ]+" "\\1" block "${block}")
string(REGEX REPLACE "(^|\n)[ ]+" "\\1" main "${main}")
string(STRIP "${block}" block)
string(LENGTH "${block}" length)
string(FIND "${main}" "${block}" found)
if (length LESS 100 OR found EQUAL -1)
  message(FATAL_ERROR "README.md's C++ block is not an excerpt of Examples/Consumer/main.cxx: "
    "update it")
endif ()
