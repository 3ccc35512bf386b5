# Fuzz targets (issue 9, item 4): every message decoder and handler path and
# the config loader. See README.md in this folder for what each covers and
# how to fuzz for long.
#
#  SWARM_BUILD_FUZZERS=ON with clang (libFuzzer, Debian's clang 14 +
#    libclang-rt-14-dev): libFuzzer executables in <build>/tests/fuzz/<target>;
#    the ctest entry <target>_corpus replays the checked-in corpus and fuzzes
#    for SWARM_FUZZ_CI_SECONDS more (new inputs go to the build folder).
#  otherwise (GCC, or clang without libFuzzer): the same targets with a main
#    that replays the checked-in corpus tests/fuzz/corpus/<target>/ (seeds,
#    what long runs found, reproducers of past findings), under ASan and
#    UBSan when available. ctest labels `unit;faults` either way.
set(SWARM_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
get_filename_component(SWARM_FUZZ_REPO ${SWARM_FUZZ_DIR}/../.. REALPATH)
set(SWARM_FUZZ_CI_SECONDS 4 CACHE STRING "seconds of fuzzing per target in the ctest entries of a libFuzzer build")

include(CheckCXXSourceCompiles)
set(SWARM_FUZZ_LIBFUZZER OFF)
if(SWARM_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
    set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
    check_cxx_source_compiles([[
      #include <cstddef>
      #include <cstdint>
      extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }]] SWARM_FUZZ_HAVE_LIBFUZZER)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    set(SWARM_FUZZ_LIBFUZZER ${SWARM_FUZZ_HAVE_LIBFUZZER})
  endif()
  if(NOT SWARM_FUZZ_LIBFUZZER)
    message(WARNING "SWARM_BUILD_FUZZERS: libFuzzer needs clang with its runtime (Debian: clang-14 "
                    "libclang-rt-14-dev; configure with CC=clang CXX=clang++). Building the corpus "
                    "replay runners instead.")
  endif()
endif()

# The sanitizers the targets are built with. With fuzzers, the whole build
# should carry -fsanitize=fuzzer-no-link,address,undefined (CMAKE_CXX_FLAGS,
# see README.md) so that libFuzzer sees the coverage of every library.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined")
check_cxx_source_compiles("int main() { return 0; }" SWARM_FUZZ_HAVE_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
set(SWARM_FUZZ_SANITIZERS "")
if(SWARM_FUZZ_HAVE_SANITIZERS)
  set(SWARM_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endif()

add_library(swarm_fuzz_support STATIC ${SWARM_FUZZ_DIR}/fuzz_support.cpp)
target_include_directories(swarm_fuzz_support PUBLIC ${SWARM_FUZZ_DIR})
target_compile_definitions(swarm_fuzz_support PUBLIC SWARM_SOURCE_DIR="${SWARM_FUZZ_REPO}")
target_link_libraries(swarm_fuzz_support PUBLIC swarm_inject swarm_bridge swarm_lcmtypes)

# The process nodes, compiled from their own sources (not their main()).
file(GLOB SWARM_FUZZ_AGENT_SOURCES ${SWARM_FUZZ_REPO}/agents/*.cpp)
list(FILTER SWARM_FUZZ_AGENT_SOURCES EXCLUDE REGEX "agent_main\\.cpp$")
file(GLOB SWARM_FUZZ_SIM_SOURCES ${SWARM_FUZZ_REPO}/simulator/*.cpp)
list(FILTER SWARM_FUZZ_SIM_SOURCES EXCLUDE REGEX "sim_main\\.cpp$")

# swarm_add_fuzzer(NAME <target> SOURCES ... LIBS ... [INCLUDES ...])
function(swarm_add_fuzzer)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS;INCLUDES" ${ARGN})
  if(SWARM_FUZZ_LIBFUZZER)
    add_executable(${F_NAME} ${F_SOURCES})
    target_compile_options(${F_NAME} PRIVATE -fsanitize=fuzzer ${SWARM_FUZZ_SANITIZERS})
    target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer ${SWARM_FUZZ_SANITIZERS})
    # New inputs go to the build folder (the first corpus folder libFuzzer
    # is given), never into the checked-in corpus.
    set(fresh ${CMAKE_CURRENT_BINARY_DIR}/new-inputs/${F_NAME})
    file(MAKE_DIRECTORY ${fresh})
    set(replay ${F_NAME} -max_total_time=${SWARM_FUZZ_CI_SECONDS} -timeout=10 -rss_limit_mb=2048
        -print_final_stats=1 ${fresh} ${SWARM_FUZZ_DIR}/corpus/${F_NAME})
  else()
    add_executable(${F_NAME} ${F_SOURCES} ${SWARM_FUZZ_DIR}/fuzz_replay_main.cpp)
    target_compile_options(${F_NAME} PRIVATE ${SWARM_FUZZ_SANITIZERS})
    target_link_options(${F_NAME} PRIVATE ${SWARM_FUZZ_SANITIZERS})
    set(replay ${F_NAME} ${SWARM_FUZZ_DIR}/corpus/${F_NAME})
  endif()
  if(SWARM_FUZZ_HAVE_SANITIZERS AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize=[a-z,]*address")
    # The libraries are built without ASan, under which Eigen switches to its
    # own aligned malloc: a matrix allocated in a library and freed here (or
    # the reverse) would be freed with the wrong scheme. Keep glibc's, as the
    # libraries do (ASan's malloc aligns to 16 bytes too).
    target_compile_definitions(${F_NAME} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  target_link_libraries(${F_NAME} PRIVATE swarm_fuzz_support ${F_LIBS})
  target_include_directories(${F_NAME} PRIVATE ${F_INCLUDES})
  set_target_properties(${F_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME ${F_NAME}_corpus COMMAND ${replay})
  # LeakSanitizer needs ptrace, which some containers refuse; leaks are not what these look for.
  set_tests_properties(${F_NAME}_corpus PROPERTIES LABELS "unit;faults" TIMEOUT 120
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

swarm_add_fuzzer(NAME fuzz_decode SOURCES ${SWARM_FUZZ_DIR}/fuzz_decode.cpp LIBS swarm_logio)
swarm_add_fuzzer(NAME fuzz_auth SOURCES ${SWARM_FUZZ_DIR}/fuzz_auth.cpp LIBS swarm_bridge)
swarm_add_fuzzer(NAME fuzz_log SOURCES ${SWARM_FUZZ_DIR}/fuzz_log.cpp LIBS swarm_logio)
swarm_add_fuzzer(NAME fuzz_config SOURCES ${SWARM_FUZZ_DIR}/fuzz_config.cpp
                 LIBS swarm_scenario swarm_formation swarm_dynamics swarm_world swarm_common)
swarm_add_fuzzer(NAME fuzz_agent SOURCES ${SWARM_FUZZ_DIR}/fuzz_agent.cpp ${SWARM_FUZZ_AGENT_SOURCES}
                 LIBS swarm_autonomy swarm_scenario swarm_bridge swarm_scenario_bus swarm_conversions INCLUDES ${SWARM_FUZZ_REPO}/agents
                 ${SWARM_FUZZ_REPO}/simulator)
swarm_add_fuzzer(NAME fuzz_sim SOURCES ${SWARM_FUZZ_DIR}/fuzz_sim.cpp ${SWARM_FUZZ_SIM_SOURCES}
                 LIBS swarm_simulation swarm_scenario swarm_bridge swarm_scenario_bus swarm_conversions INCLUDES ${SWARM_FUZZ_REPO}/simulator
                 ${SWARM_FUZZ_REPO}/agents)

# The seed corpora are made by this tool from the shipped configs and
# plausible messages (tests/fuzz/README.md); it is not run by the build.
add_executable(fuzz_make_corpus ${SWARM_FUZZ_DIR}/make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE swarm_fuzz_support swarm_logio)
set_target_properties(fuzz_make_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
