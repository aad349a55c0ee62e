# SPDX-License-Identifier: GPL-3.0-or-later
# Runs Doxygen on the package and fails when it writes any warning.
file(REMOVE_RECURSE "${DOC_OUTPUT_DIR}")
file(MAKE_DIRECTORY "${DOC_OUTPUT_DIR}")
set(ENV{MSC_DOC_OUTPUT_DIR} "${DOC_OUTPUT_DIR}")
execute_process(COMMAND "${DOXYGEN}" Doxyfile WORKING_DIRECTORY "${DOC_SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen failed with code ${rc}")
endif()
file(READ "${DOC_OUTPUT_DIR}/doxygen_warnings.log" warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "Doxygen warnings:\n${warnings}")
endif()
message(STATUS "Documentation built without warnings: ${DOC_OUTPUT_DIR}/html/index.html")
