swarm_add_gtest(NAME record_test SOURCES answer_ledger_test.cpp scan_thinning_test.cpp LIBS swarm_record)
