# Unit tests of the child-process helper (tools/process): real short-lived
# processes (sh, sleep), no LCM.
swarm_add_gtest(NAME child_process_test SOURCES child_process_test.cpp LIBS swarm_process)
# swarm-launch's supervisor (tools/launch): start, reap, stop with the
# child's own signal, stop order (the recorder last), start-up errors.
swarm_add_gtest(NAME supervisor_test SOURCES supervisor_test.cpp LIBS swarm_supervisor)
