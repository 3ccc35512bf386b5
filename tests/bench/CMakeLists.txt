# The optional peer benchmark (tools/bench/peer): its failure path always (an
# install that cannot happen gives "not measured" with a reason, exit 3), and
# a tiny flight (2 drones, 2 s; numba compiles PyFlyt's PIDs first, 1-2 min on
# a loaded machine) when build/peer-venv is installed; skipped
# (ctest shows "Skipped") when it is not. CI does not install the peer: the
# install took 192 s here (pip, with a warm cache, on the loaded 2 cores), more
# than a CI run should spend on an optional comparison; `tools/swarm-bench`
# installs it on first use.
add_test(NAME peer_bench
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peer_bench_test.py
                 --peer-bench ${PROJECT_SOURCE_DIR}/tools/bench/peer/peer-bench
                 --venv ${CMAKE_BINARY_DIR}/peer-venv --summary ${SWARM_BIN_DIR}/swarm-bench-summary
                 --out ${CMAKE_BINARY_DIR}/test-runs/peer_bench)
set_tests_properties(peer_bench PROPERTIES LABELS "system" TIMEOUT 600 SKIP_RETURN_CODE 77)
