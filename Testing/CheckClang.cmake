# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Compiles the given sources with another compiler, syntax only (no code generation: a few
# seconds a file), so that the module keeps building with Clang as well as GCC, and also
# with the portable fallbacks of ObscurancePlatform.h (what a compiler without GCC's
# builtins gets).  Run by ctest ("build: Filters with clang"), with
#   -DCOMPILER=clang++ -DSOURCES=a.cxx|b.cxx -DINCLUDES=dir|dir -DSYSTEM_INCLUDES=dir|dir
#   -DFALLBACK_SOURCES=a.cxx
# (lists separated by '|' or ';').  Fails on any error or warning of our own code (-Werror;
# VTK's headers are system headers).
foreach (_var IN ITEMS COMPILER SOURCES INCLUDES)
  if (NOT DEFINED ${_var})
    message(FATAL_ERROR "CheckClang.cmake: ${_var} is not set")
  endif ()
endforeach ()
foreach (_var IN ITEMS SOURCES INCLUDES SYSTEM_INCLUDES FALLBACK_SOURCES)
  string(REPLACE "|" ";" ${_var} "${${_var}}")
endforeach ()

set(_flags -std=c++17 -fsyntax-only -Wall -Wextra -Werror)
foreach (_dir IN LISTS INCLUDES)
  list(APPEND _flags "-I${_dir}")
endforeach ()
foreach (_dir IN LISTS SYSTEM_INCLUDES)
  list(APPEND _flags "-isystem" "${_dir}")
endforeach ()

set(_failed "")
macro (_check _source)
  execute_process(COMMAND "${COMPILER}" ${_flags} ${ARGN} "${_source}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if (NOT _rc EQUAL 0)
    message("${_out}")
    list(APPEND _failed "${_source} ${ARGN}")
  endif ()
endmacro ()

foreach (_source IN LISTS SOURCES)
  _check("${_source}")
endforeach ()
foreach (_source IN LISTS FALLBACK_SOURCES)
  _check("${_source}" -DOBSCURANCE_PORTABLE_FALLBACKS=1)
endforeach ()

if (_failed)
  message(FATAL_ERROR "${COMPILER} failed on: ${_failed}")
endif ()
list(LENGTH SOURCES _count)
list(LENGTH FALLBACK_SOURCES _fallbacks)
message(STATUS "${COMPILER}: ${_count} sources, ${_fallbacks} also with the portable fallbacks: OK")
