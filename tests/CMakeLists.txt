include(GoogleTest)

# Every test binary runs with SUMO_HOME set (SUMO's XML validation needs it).
set(AUTONOVI_TEST_ENV "SUMO_HOME=/usr/share/sumo")
# Scratch directory of the tests (AUTONOVI_TEST_TMP_DIR; the scenario tests keep
# their run directories there) inside this build tree, so two builds testing
# at once do not share run directories.
set(AUTONOVI_TEST_TMP_DIR "${CMAKE_BINARY_DIR}/test_tmp")

function(autonovi_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;FIXTURES" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE AUTONOVI_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                               AUTONOVI_TEST_TMP_DIR="${AUTONOVI_TEST_TMP_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set(extra_properties)
  if(ARG_FIXTURES)
    set(extra_properties FIXTURES_REQUIRED "${ARG_FIXTURES}")
  endif()
  gtest_discover_tests(${name}
    PROPERTIES ENVIRONMENT "${AUTONOVI_TEST_ENV}" TIMEOUT ${ARG_TIMEOUT} ${extra_properties}
    DISCOVERY_TIMEOUT 60)
  # Labels are set after discovery from the list of discovered tests:
  # gtest_discover_tests would split a list of labels into separate property
  # arguments (ctest -L sumo, -L slurm would then find nothing).
  if(ARG_LABELS)
    set(label_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${label_file}"
         "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_file}")
  endif()
endfunction()

# The core must stay SUMO-free: fail if any controller/ or dynamics/ file
# includes a SUMO header.
add_test(NAME core_has_no_sumo_headers
  COMMAND ${CMAKE_COMMAND} -DROOT=${AUTONOVI_SOURCE_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_sumo.cmake)

# The planner's shape (issue 11): Plan() at most 60 lines, no function in
# controller/ over 80, and a unit-test file for every stage.
add_test(NAME planner_shape
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py ${AUTONOVI_SOURCE_ROOT})

add_subdirectory(controller)
add_subdirectory(dynamics)
add_subdirectory(bridge)
add_subdirectory(experiments)
