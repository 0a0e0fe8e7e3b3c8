# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# A project that uses an installed VTK Obscurance, as any other project would:
#   cmake -S Examples/Consumer -B consumer-build -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.16)
project(ObscuranceConsumer LANGUAGES CXX)

find_package(VTKObscurance REQUIRED)

add_executable(consumer main.cxx)
target_link_libraries(consumer PRIVATE Obscurance::Filters)
