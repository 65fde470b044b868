# The robot side. The adapter (conversions between naoqi_driver's topics and the step's
# StepInput/StepOutput) is ROS-free and always built; the ROS 1 node, the bag writer of
# `walkmate-bench run --bag` and the ros_ tests are built when ROS 1's Debian packages are found
# (scripts/install-deps.sh installs them; WALKMATE_ROS=OFF turns them off).
add_library(walkmate_ros_adapter STATIC
  adapter/src/naoqi_adapter.cpp adapter/src/input_assembler.cpp adapter/src/node_config.cpp)
target_include_directories(walkmate_ros_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/adapter/include)
target_link_libraries(walkmate_ros_adapter PUBLIC walkmate::walkmate PRIVATE walkmate_warnings)

option(WALKMATE_ROS "Build the ROS 1 node and bag tools when ROS 1 is found" ON)
# Found by header and library rather than through catkin's CMake configs: those pull in Debian's
# ROS 2 pluginlib/ament modules (through rosbag_storage), which need ament's Python package.
set(walkmate_ros_headers ros/ros.h rosbag/bag.h tf2_ros/transform_listener.h topic_tools/shape_shifter.h
  std_msgs/Float64.h std_srvs/Trigger.h std_srvs/SetBool.h sensor_msgs/LaserScan.h sensor_msgs/Range.h
  geometry_msgs/TwistStamped.h nav_msgs/Path.h nav_msgs/Odometry.h diagnostic_msgs/DiagnosticArray.h
  visualization_msgs/MarkerArray.h tf2_msgs/TFMessage.h rosgraph_msgs/Clock.h)
set(walkmate_ros_libraries roscpp rosbag rosbag_storage roscpp_serialization rostime rosconsole
  rosconsole_backend_interface tf2_ros tf2 topic_tools xmlrpcpp cpp_common console_bridge)
set(WALKMATE_HAVE_ROS OFF)
set(walkmate_ros_missing "")
if(WALKMATE_ROS)
  set(WALKMATE_HAVE_ROS ON)
  foreach(h IN LISTS walkmate_ros_headers)
    string(MAKE_C_IDENTIFIER "${h}" id)
    find_path(WALKMATE_ROS_HEADER_${id} ${h})
    if(NOT WALKMATE_ROS_HEADER_${id})
      set(WALKMATE_HAVE_ROS OFF)
      list(APPEND walkmate_ros_missing ${h})
    endif()
  endforeach()
  foreach(l IN LISTS walkmate_ros_libraries)
    find_library(WALKMATE_ROS_LIB_${l} ${l})
    if(NOT WALKMATE_ROS_LIB_${l})
      set(WALKMATE_HAVE_ROS OFF)
      list(APPEND walkmate_ros_missing lib${l})
    endif()
  endforeach()
  find_program(WALKMATE_ROSCORE roscore)
  find_program(WALKMATE_ROSBAG rosbag)
  if(NOT WALKMATE_ROSCORE OR NOT WALKMATE_ROSBAG)
    set(WALKMATE_HAVE_ROS OFF)
    list(APPEND walkmate_ros_missing "roscore/rosbag (ros-core, rosbag)")
  endif()
endif()
if(NOT WALKMATE_HAVE_ROS)
  message(STATUS "walkmate: ROS 1 node not built (missing: ${walkmate_ros_missing}); scripts/install-deps.sh installs ROS 1")
  return()
endif()
message(STATUS "walkmate: ROS 1 found: building walkmate_ros, the bag writer and the ros_ tests")

find_package(Boost REQUIRED COMPONENTS system thread)
add_library(walkmate_ros_deps INTERFACE)
# rosbag's headers include pluginlib and class_loader, which Debian installs one folder deeper.
foreach(h pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp rcutils/types.h
    ament_index_cpp/get_package_prefix.hpp)
  string(MAKE_C_IDENTIFIER "${h}" id)
  find_path(WALKMATE_ROS_EXTRA_${id} ${h} PATH_SUFFIXES pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(WALKMATE_ROS_EXTRA_${id})
    target_include_directories(walkmate_ros_deps SYSTEM INTERFACE ${WALKMATE_ROS_EXTRA_${id}})
  endif()
endforeach()
foreach(l IN LISTS walkmate_ros_libraries)
  target_link_libraries(walkmate_ros_deps INTERFACE ${WALKMATE_ROS_LIB_${l}})
endforeach()
target_link_libraries(walkmate_ros_deps INTERFACE Boost::system Boost::thread)

# The ROS message conversions shared by the node, the bag writer and the test checker.
add_library(walkmate_ros_msgs STATIC common/ros_messages.cpp)
target_include_directories(walkmate_ros_msgs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(walkmate_ros_msgs PUBLIC walkmate_ros_adapter walkmate_ros_deps PRIVATE walkmate_warnings)

add_executable(walkmate_ros node/walkmate_node.cpp)
target_link_libraries(walkmate_ros PRIVATE walkmate_ros_msgs walkmate_warnings)
# The build's ROS package folder (package.xml, the node, the launch files): roslaunch finds the
# node there with ROS_PACKAGE_PATH=<build>/ros/package.
set(WALKMATE_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/package)
set_target_properties(walkmate_ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${WALKMATE_ROS_PACKAGE_DIR}/walkmate)
configure_file(package.xml ${WALKMATE_ROS_PACKAGE_DIR}/walkmate/package.xml COPYONLY)
foreach(f walkmate.launch replay.launch)
  configure_file(launch/${f} ${WALKMATE_ROS_PACKAGE_DIR}/walkmate/launch/${f} COPYONLY)
endforeach()
install(TARGETS walkmate_ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY launch/ DESTINATION ${CMAKE_INSTALL_DATADIR}/walkmate/launch)

# `walkmate-bench run --bag`: the walk writer (its own file; cmd_run.cpp only calls it).
if(TARGET walkmate-bench)
  add_library(walkmate_ros_bag STATIC bag/walk_bag.cpp)
  target_include_directories(walkmate_ros_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bag)
  target_link_libraries(walkmate_ros_bag PUBLIC walkmate_ros_msgs PRIVATE walkmate_warnings)
  target_include_directories(walkmate_ros_bag PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(walkmate-bench PRIVATE walkmate_ros_bag)
  target_compile_definitions(walkmate-bench PRIVATE WALKMATE_HAVE_ROSBAG)
endif()

if(WALKMATE_BUILD_TESTS AND TARGET walkmate-bench)
  add_subdirectory(test)
endif()
