# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation must build without a single Doxygen warning: the test doc_no_warnings
# fails otherwise and prints them.
find_package(Doxygen)
if(DOXYGEN_FOUND)
  add_test(NAME doc_no_warnings
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
                   -DDOC_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DDOC_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
                   -DDOC_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DDOC_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
else()
  message(WARNING "Doxygen not found: the documentation test is not registered")
endif()
