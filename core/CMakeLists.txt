# Pure libraries. Each one links only Eigen/YAML/its own third-party library;
# none links LCM or reads a clock (time is always an argument).

# swarm_pure_library(<name> SOURCES <files> LIBS <libraries>): one library of a
# core folder, the same way for each: users include "<folder>/<header>.hpp",
# and it links the given libraries (PUBLIC) and nothing else.
function(swarm_pure_library name)
  cmake_parse_arguments(L "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${name} PUBLIC ${L_LIBS})
endfunction()

add_subdirectory(common)
foreach(lib formation dynamics world scenario autonomy simulation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
