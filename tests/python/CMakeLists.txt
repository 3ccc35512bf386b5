# The Python side through the real system (label system, private network
# namespace each): the Python follower in a lockstep flight and on Ctrl-C,
# and swarm-export read back with the mcap reader. Run by the build's venv.
if(NOT SWARM_PYTHON)
  return()
endif()
function(swarm_add_python_test name script timeout)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME ${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh ${SWARM_BIN_DIR}/swarm-python
                   ${CMAKE_CURRENT_SOURCE_DIR}/${script} --bin ${SWARM_BIN_DIR} --src ${PROJECT_SOURCE_DIR} --out ${out})
  set_tests_properties(${name} PROPERTIES LABELS system TIMEOUT ${timeout})
endfunction()
swarm_add_python_test(python_follower_flight python_follower_flight_test.py 300)
swarm_add_python_test(python_follower_signal python_follower_signal_test.py 200)
swarm_add_python_test(swarm_export_mcap swarm_export_test.py 200)
swarm_add_python_test(swarm_view_browser swarm_view_browser_test.py 180)
# The run's OctoMap, range hits and a failsafe drone on the page (a forest only the .bt holds).
swarm_add_python_test(swarm_view_world swarm_view_world_test.py 120)
# swarm-view --foxglove: the live run on foxglove-sdk's WebSocket server, read by a foxglove.websocket.v1 client.
swarm_add_python_test(swarm_view_foxglove swarm_view_foxglove_test.py 120)
# tools/swarm-spy (lcm-spy, Java) on Xvfb: needs the types jar (a JDK at configure time).
if(TARGET swarm_lcmtypes_jar)
  swarm_add_python_test(swarm_spy swarm_spy_test.py 120)
endif()
