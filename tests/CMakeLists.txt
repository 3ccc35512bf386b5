# Unit tests (label unit) link only the library they test; system tests
# (labels system, timing, faults, experiments) run the real binaries over
# LCM multicast inside private network namespaces (tests/netns_run.sh).
include(GoogleTest)

# Entries written with a --gtest_filter of their own fail when GoogleTest ran
# nothing: a filter that matches no test (a renamed test) would pass silently.
set(SWARM_NO_TEST_RAN "Running 0 tests from 0 test suites")

# swarm_add_gtest(NAME name SOURCES ... LIBS ... [LABELS ...])
function(swarm_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
  # More than one label: gtest_discover_tests passes PROPERTIES through a
  # command line that splits ;-lists, so only the first label would stay.
  # Set the whole list after discovery instead, from the list of discovered
  # tests (<target>_TESTS), in an include file ctest reads after its own.
  list(LENGTH T_LABELS n_labels)
  if(n_labels GREATER 1)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake")
    file(WRITE "${labels_file}"
         "if(${T_NAME}_TESTS)\n  set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()

# SWARM_SKIP_TEST_DIRS: test folders to leave out of a build (a developer
# working on one part while another folder is mid-change).
set(SWARM_SKIP_TEST_DIRS "" CACHE STRING "test folders not to build (;-list)")
foreach(dir common process agents formation dynamics world scenario autonomy simulation bridge logio report record render system experiments timing faults fuzz sweep python bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST SWARM_SKIP_TEST_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
