# tools/swarm-sweep through the real system: a tiny sweep of the paper's
# free-space scenario (2 seeds, short flights), its tables against each run's
# metrics.json, concurrent runs against sequential ones (log digests), and
# resuming after an interrupt. The sweep gives every run its own network
# namespace (root); without root the test is skipped.
add_test(NAME sweep_table_isolation_resume
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py
                 --bin-dir ${SWARM_BIN_DIR} --out ${CMAKE_BINARY_DIR}/test-runs/sweep)
set_tests_properties(sweep_table_isolation_resume PROPERTIES LABELS "system" TIMEOUT 240 SKIP_RETURN_CODE 77)

# Its pure parts (statistics, sweep file, derived scenario, digest, metrics): no runs.
add_test(NAME sweep_unit COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_unit_test.py)
set_tests_properties(sweep_unit PROPERTIES LABELS "unit" TIMEOUT 60)

# The same sweep on a local Dask cluster (scheduler + two worker processes)
# and on the local pool: the same tables (tools/swarm-sweep --cluster).
add_test(NAME sweep_dask_cluster_matches_local
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cluster_test.py
                 --bin-dir ${SWARM_BIN_DIR} --out ${CMAKE_BINARY_DIR}/test-runs/sweep_cluster)
set_tests_properties(sweep_dask_cluster_matches_local PROPERTIES LABELS "system" TIMEOUT 300 SKIP_RETURN_CODE 77)
