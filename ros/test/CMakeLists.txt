# The ros_ tests: a recorded walk (walkmate-bench run --bag) replayed through the node with a
# real roscore. They run one at a time (RUN_SERIAL): the comparison is exact, and the inline
# planner's wall-clock budget is only safe from the machine's load when nothing else runs.
add_executable(ros_replay_check replay_check.cpp)
target_link_libraries(ros_replay_check PRIVATE walkmate_ros_deps walkmate_warnings)

set(bag_dir ${CMAKE_CURRENT_BINARY_DIR}/bags)
add_test(NAME ros_bag_record
  COMMAND walkmate-bench run ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/replay_corridor.yaml --out ${bag_dir}
          --bag ${bag_dir}/replay_corridor.bag)
set_tests_properties(ros_bag_record PROPERTIES FIXTURES_SETUP ros_bag TIMEOUT 120 LABELS ros)

# The scenario's seed is 3: walkmate-bench's blend plans with seed + 1.
set(replay ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_test.sh)
set(replay_args ${bag_dir}/replay_corridor.bag ${WALKMATE_ROS_PACKAGE_DIR} $<TARGET_FILE:ros_replay_check>)
add_test(NAME ros_bag_replay_matches_step COMMAND ${replay} equivalence ${replay_args} --tolerance 0.03 --timeout 150)
add_test(NAME ros_stale_laser_safe_stop COMMAND ${replay} stale ${replay_args} --tolerance 0.03 --timeout 150)
add_test(NAME ros_therapist_services COMMAND ${replay} services ${replay_args} --tolerance 0.03 --timeout 150)
set_tests_properties(ros_bag_replay_matches_step ros_stale_laser_safe_stop ros_therapist_services PROPERTIES
  FIXTURES_REQUIRED ros_bag RUN_SERIAL TRUE TIMEOUT 240 LABELS ros
  ENVIRONMENT "PLANNING_SEED=4;STALE_FROM=8.0")
add_dependencies(ros_replay_check walkmate_ros)
# The robot's case on the wall clock (no bag, nothing publishing): walkmate.launch holds still.
add_test(NAME ros_node_waits_for_inputs COMMAND ${replay} wallclock - ${WALKMATE_ROS_PACKAGE_DIR}
  $<TARGET_FILE:ros_replay_check> --timeout 60)
set_tests_properties(ros_node_waits_for_inputs PROPERTIES RUN_SERIAL TRUE TIMEOUT 120 LABELS ros
  ENVIRONMENT "MAP_YAML=${PROJECT_SOURCE_DIR}/maps/aaf_care_home.yaml")
