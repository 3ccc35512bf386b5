# Message definitions -> C++ headers (always) and a Java jar for lcm-spy
# (when a JDK is present). LCM 1.3.1 ships no CMake package, so lcm-gen is
# driven by hand (see ../shared/PLATFORM-NOTES.md).
#
# LCM's tools come from the LCM the project links (pkg-config's prefix), never
# from PATH: `pip install lcm` puts LCM 1.5's own lcm-gen and lcm-logger first
# on PATH, and a logger that is not linked to this liblcm cannot take the
# queue shim (tools/launch/lcm_queue_shim.c). The resolved paths are compiled
# into the programs that run them (bridge/lcm_tools.hpp).
pkg_get_variable(SWARM_LCM_PREFIX lcm prefix)
foreach(tool lcm-gen lcm-logger lcm-logplayer)
  string(TOUPPER ${tool} var)
  string(REPLACE "-" "_" var "SWARM_${var}")
  find_program(${var} ${tool} PATHS ${SWARM_LCM_PREFIX}/bin NO_DEFAULT_PATH)
  if(NOT ${var})
    message(FATAL_ERROR "${tool} not found in ${SWARM_LCM_PREFIX}/bin, the bin folder of the LCM this project "
                        "builds against (pkg-config lcm, version ${LCM_VERSION}); install liblcm-bin")
  endif()
endforeach()
# The liblcm the project links: the recorder must load this same file.
list(GET LCM_LINK_LIBRARIES 0 SWARM_LIBLCM)
message(STATUS "LCM ${LCM_VERSION} tools: ${SWARM_LCM_LOGGER}, ${SWARM_LCM_LOGPLAYER}, ${SWARM_LCM_GEN}; "
               "library ${SWARM_LIBLCM}")
set(LCM_GEN ${SWARM_LCM_GEN})
file(GLOB SWARM_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)

# The files lcm-gen writes for the types, one per type: DIR/swarmmsg/<type>EXT.
function(swarm_lcm_outputs out_var dir ext)
  set(files)
  foreach(lcm_file ${SWARM_LCM_FILES})
    get_filename_component(type_name ${lcm_file} NAME_WE)
    list(APPEND files ${dir}/swarmmsg/${type_name}${ext})
  endforeach()
  set(${out_var} ${files} PARENT_SCOPE)
endfunction()

set(SWARM_LCM_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/cpp)
swarm_lcm_outputs(SWARM_LCM_HEADERS ${SWARM_LCM_CPP_DIR} .hpp)

add_custom_command(
  OUTPUT ${SWARM_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARM_LCM_CPP_DIR}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${SWARM_LCM_CPP_DIR} ${SWARM_LCM_FILES}
  DEPENDS ${SWARM_LCM_FILES}
  COMMENT "lcm-gen: C++ headers for swarmmsg"
  VERBATIM)
add_custom_target(swarm_lcmtypes_gen DEPENDS ${SWARM_LCM_HEADERS})

add_library(swarm_lcmtypes INTERFACE)
add_dependencies(swarm_lcmtypes swarm_lcmtypes_gen)
target_include_directories(swarm_lcmtypes INTERFACE ${SWARM_LCM_CPP_DIR})
target_link_libraries(swarm_lcmtypes INTERFACE PkgConfig::LCM)

# Python modules (package swarmmsg) for python/ and examples/: build/python,
# put on the venv's path by python/CMakeLists.txt.
if(SWARM_PYTHON)
  set(SWARM_PY_TYPES_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "generated Python types")
  swarm_lcm_outputs(SWARM_PY_TYPE_FILES ${SWARM_PY_TYPES_DIR} .py)
  add_custom_command(
    OUTPUT ${SWARM_PY_TYPE_FILES}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${SWARM_PY_TYPES_DIR}/swarmmsg
    COMMAND ${LCM_GEN} --python --ppath ${SWARM_PY_TYPES_DIR} ${SWARM_LCM_FILES}
    DEPENDS ${SWARM_LCM_FILES}
    COMMENT "lcm-gen: Python types for swarmmsg"
    VERBATIM)
  add_custom_target(swarm_lcmtypes_py DEPENDS ${SWARM_PY_TYPE_FILES})
endif()

# Java classes for lcm-spy: build/lcmtypes/swarmmsg.jar
find_package(Java COMPONENTS Development QUIET)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND LCM_JAR)
  set(SWARM_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(SWARM_LCM_JAR ${CMAKE_CURRENT_BINARY_DIR}/swarmmsg.jar)
  add_custom_command(
    OUTPUT ${SWARM_LCM_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${SWARM_LCM_JAVA_DIR}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARM_LCM_JAVA_DIR}/src ${SWARM_LCM_JAVA_DIR}/classes
    COMMAND ${LCM_GEN} --java --jpath ${SWARM_LCM_JAVA_DIR}/src ${SWARM_LCM_FILES}
    COMMAND sh -c "${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR} -d ${SWARM_LCM_JAVA_DIR}/classes ${SWARM_LCM_JAVA_DIR}/src/swarmmsg/*.java"
    COMMAND ${Java_JAR_EXECUTABLE} cf ${SWARM_LCM_JAR} -C ${SWARM_LCM_JAVA_DIR}/classes .
    DEPENDS ${SWARM_LCM_FILES}
    COMMENT "lcm-gen + javac: swarmmsg.jar for lcm-spy"
    VERBATIM)
  add_custom_target(swarm_lcmtypes_jar ALL DEPENDS ${SWARM_LCM_JAR})
  message(STATUS "lcm-spy type jar: ${SWARM_LCM_JAR}")
else()
  message(STATUS "No JDK or lcm.jar: skipping the lcm-spy type jar")
endif()

# swarm_lcm_tools: the header with those paths, for every program and test
# that runs an LCM tool.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/bridge/lcm_tools.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bridge/lcm_tools.hpp
               @ONLY)
add_library(swarm_lcm_tools INTERFACE)
target_include_directories(swarm_lcm_tools INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_subdirectory(bridge)
