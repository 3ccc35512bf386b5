# tools/swarm-sweep's pure parts (statistics, sweep file, derived scenario,
# digest, metrics): no runs.
add_test(NAME sweep_unit COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_unit_test.py)
set_tests_properties(sweep_unit PROPERTIES LABELS "unit" TIMEOUT 60)
