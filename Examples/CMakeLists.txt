# --- saliency_map.py: colour-coded saliency map (vtkImageSaliency, vtkViewpointSaliency) ---
if (BUILD_TESTING)
  set(_saliency_example "${CMAKE_CURRENT_SOURCE_DIR}/Python/saliency_map.py")
  set(_saliency_pythonpath "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
  add_test(NAME example.saliency_map.help
    COMMAND "${Python3_EXECUTABLE}" "${_saliency_example}" --help)
  set_tests_properties(example.saliency_map.help PROPERTIES
    ENVIRONMENT "${_saliency_pythonpath}")
  # Rendering needs an X server: Xvfb when it is installed.
  find_program(OBSCURANCE_XVFB_RUN xvfb-run)
  if (OBSCURANCE_XVFB_RUN)
    add_test(NAME example.saliency_map.render
      COMMAND "${OBSCURANCE_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
        "${Python3_EXECUTABLE}" "${_saliency_example}" --size 48 --directions 12
        --viewpoints 12 --width 256 -o "${CMAKE_CURRENT_BINARY_DIR}/saliency_map.png")
    set_tests_properties(example.saliency_map.render PROPERTIES
      ENVIRONMENT "${_saliency_pythonpath}" TIMEOUT 120)
  endif ()
endif ()
# --- end saliency_map.py ---
