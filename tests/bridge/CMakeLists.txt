swarm_add_gtest(NAME bridge_test SOURCES bus_test.cpp lcm_url_test.cpp LIBS swarm_bridge)

# The direct receive path needs real multicast: each case in its own private
# network namespace (tests/netns_run.sh), like the system tests.
add_executable(direct_receive_test direct_receive_test.cpp)
target_link_libraries(direct_receive_test PRIVATE swarm_bridge GTest::gtest GTest::gtest_main)
foreach(t MessagesPublishedByLcmArriveInOrderWithTheKernelsStamp LongMessagesAreReassembledFromLcmsFragments DatagramsTheKernelDropsAreCounted
          ForeignAndBrokenDatagramsAreCountedAndDropped
          HandleUntilAnySleepsThroughOtherChannelsButHandlesThem WorksOnASingleGroupPortAndBesideRegexSubscriptions
          ReadyFdWakesForAnyOfManySocketsAndDrainTakesWhatTheyHold ALongMessageSurvivesItsSendersNextOneOnAnotherPort)
  add_test(NAME DirectReceive.${t}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:direct_receive_test> --gtest_filter=DirectReceive.${t})
  set_tests_properties(DirectReceive.${t} PROPERTIES LABELS "system" TIMEOUT 60 FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
endforeach()

# The pose and affine conversions' wire layout and round trip.
swarm_add_gtest(NAME conversions_test SOURCES conversions_test.cpp LIBS swarm_conversions)
