# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Checks of the docs themselves (issue 19): every measured figure in README.md and docs/*.md
# against the committed JSON it names, and each gallery picture's effect measured on a small
# version of its scene.  Kept apart from Testing/CMakeLists.txt, which registers the library's
# tests.

# Plain Python, no build output: fails when a figure has no source or differs from its JSON.
add_test(NAME "docs: measured figures match their JSON"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check_docs_numbers.py")
set_tests_properties("docs: measured figures match their JSON" PROPERTIES
  LABELS docs TIMEOUT 60)

# docs/benchmarks/ holds measurement history, outside the default set; the clinical-size page
# is issue 21's report, kept current, so it is checked too.
add_test(NAME "docs: the clinical-size report's figures match their JSON"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check_docs_numbers.py"
    "${CMAKE_SOURCE_DIR}/docs/benchmarks/clinical.md")
set_tests_properties("docs: the clinical-size report's figures match their JSON" PROPERTIES
  LABELS docs TIMEOUT 60)

# The checker must fail on a wrong figure: a copy of a page with one number changed.
add_test(NAME "docs: the figure checker catches a wrong number"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_checker.py"
    "${CMAKE_SOURCE_DIR}/scripts/check_docs_numbers.py"
    "${CMAKE_CURRENT_BINARY_DIR}/checker")
set_tests_properties("docs: the figure checker catches a wrong number" PROPERTIES
  LABELS docs TIMEOUT 60)

# The Low/High mapping as the pages describe it: as the shader does it.
add_test(NAME "docs: Low/High described as the shader maps it"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_low_high_text.py"
    "${CMAKE_SOURCE_DIR}")
set_tests_properties("docs: Low/High described as the shader maps it" PROPERTIES
  LABELS docs TIMEOUT 60)

# The gallery's effects on 64^3 phantoms at 128 x 128 pixels (a few seconds each on llvmpipe).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, scipy, PIL"
  RESULT_VARIABLE _gallery_modules OUTPUT_QUIET ERROR_QUIET)
foreach (_figure IN ITEMS bleeding rho dmax directions lowhigh)
  set(_name "gallery: ${_figure} shows its effect")
  if (_gallery_modules EQUAL 0)
    add_test(NAME "${_name}"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_gallery_effects.py"
        --exe "$<TARGET_FILE:obscurance>" --work "${CMAKE_CURRENT_BINARY_DIR}/gallery"
        --json "${CMAKE_CURRENT_BINARY_DIR}/gallery/${_figure}.json" ${_figure})
    set_tests_properties("${_name}" PROPERTIES
      LABELS "docs;rendering" TIMEOUT 240 FAIL_REGULAR_EXPRESSION "FAIL: ")
  else ()
    obscurance_add_skipped_test(NAME "${_name}" LABELS docs rendering
      REASON "numpy, scipy or PIL missing for ${Python3_EXECUTABLE} (python3-numpy, python3-scipy, python3-pil)")
  endif ()
endforeach ()

# The habits of an open-source tree: a licence line in every source file, C++ formatted as
# .clang-format says (VTK's style; clang-format-14, which scripts/setup.sh installs).
add_test(NAME "style: every source file names its licence (SPDX)"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check_spdx.py")
set_tests_properties("style: every source file names its licence (SPDX)" PROPERTIES
  LABELS "docs;style" TIMEOUT 60)
add_test(NAME "style: the licence and gallery-load checkers catch bad input"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_style_checkers.py"
    "${CMAKE_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/style-licence-load" licence-load)
set_tests_properties("style: the licence and gallery-load checkers catch bad input" PROPERTIES
  LABELS "docs;style" TIMEOUT 120)
find_program(OBSCURANCE_CLANG_FORMAT NAMES clang-format-14)
if (OBSCURANCE_CLANG_FORMAT)
  add_test(NAME "style: C++ formatted as .clang-format says"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check_format.py"
      --clang-format "${OBSCURANCE_CLANG_FORMAT}")
  set_tests_properties("style: C++ formatted as .clang-format says" PROPERTIES
    LABELS "docs;style" TIMEOUT 300)
  add_test(NAME "style: the format checker catches unformatted C++"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_style_checkers.py"
      "${CMAKE_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/style-format" format)
  set_tests_properties("style: the format checker catches unformatted C++" PROPERTIES
    LABELS "docs;style" TIMEOUT 120)
else ()
  foreach (_name IN ITEMS "style: C++ formatted as .clang-format says"
                          "style: the format checker catches unformatted C++")
    obscurance_add_skipped_test(NAME "${_name}"
      LABELS docs style REASON "clang-format-14 not found (scripts/setup.sh installs it)")
  endforeach ()
endif ()

# The gallery's captions carry times: they must come from a run on an idle machine.
add_test(NAME "docs: the gallery was timed on an idle machine"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_gallery_load.py")
set_tests_properties("docs: the gallery was timed on an idle machine" PROPERTIES
  LABELS docs TIMEOUT 60)
