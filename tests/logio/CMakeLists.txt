# tools/logio: RunTimeline (one pass, one sequence rule, sizes), the tick
# grouping and the formation target, on synthetic logs with known answers;
# LogTail on a log written piece by piece.
swarm_add_gtest(NAME logio_test SOURCES run_timeline_test.cpp tick_grouper_test.cpp payload_guard_test.cpp log_tail_test.cpp
  LIBS swarm_logio)
