# The API reference (Doxygen) of the public headers: `cmake --build build --target docs`
# writes build/docs/api/html/index.html. Not part of `all`; skipped when doxygen is missing.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(STATUS "doxygen not found: no `docs` target and no doxygen_warnings test")
  return()
endif()

# MathJax typesets the formulas from Debian's libjs-mathjax, so the pages work offline.
find_path(DYNLIFT_MATHJAX_DIR MathJax.js
          PATHS /usr/share/javascript/mathjax /usr/share/mathjax NO_DEFAULT_PATH)
if(NOT DYNLIFT_MATHJAX_DIR)
  message(STATUS "libjs-mathjax not found: the API docs build, but their formulas show as TeX")
  set(DYNLIFT_MATHJAX_DIR /usr/share/javascript/mathjax)
endif()

set(DYNLIFT_DOCS_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/api)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(docs
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DYNLIFT_DOCS_OUTPUT_DIR}
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "API reference (Doxygen): ${DYNLIFT_DOCS_OUTPUT_DIR}/html/index.html"
  VERBATIM)

# Doxygen exits non-zero on any warning (WARN_AS_ERROR = FAIL_ON_WARNINGS); the regular
# expression also catches a warning that a future doxygen might not count.
add_test(NAME doxygen_warnings
         COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
                 ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile)
set_tests_properties(doxygen_warnings PROPERTIES FAIL_REGULAR_EXPRESSION "warning:|error:")
