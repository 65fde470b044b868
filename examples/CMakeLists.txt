# Examples, built and run as tests: a control loop on walkmate::walkmate over a real map, and
# the ROS node's conversions used without ROS.
# The controller comes from walkmate::walkmate; the stand-in robot (body model, simulated
# sensors) from the simulator's own target, which a robot does not link.
add_executable(walkmate_example_control_loop control_loop.cpp)
target_link_libraries(walkmate_example_control_loop PRIVATE walkmate::walkmate walkmate::sim walkmate_warnings)
add_test(NAME example_control_loop COMMAND walkmate_example_control_loop ${PROJECT_SOURCE_DIR}/maps/aaf_care_home.yaml)

add_executable(walkmate_example_naoqi_conversions naoqi_conversions.cpp)
target_link_libraries(walkmate_example_naoqi_conversions PRIVATE walkmate_ros_adapter walkmate_warnings)
add_test(NAME example_naoqi_conversions COMMAND walkmate_example_naoqi_conversions)
set_tests_properties(example_control_loop example_naoqi_conversions PROPERTIES TIMEOUT 120 LABELS example)
