<?xml version="1.0"?>
<!-- Makes the build's ros/package/walkmate folder a ROS package, so that roslaunch finds the
     node (pkg="walkmate" type="walkmate_ros") with ROS_PACKAGE_PATH pointing there. -->
<package format="2">
  <name>walkmate</name>
  <version>0.1.0</version>
  <description>Shared-control navigation for a pushed walking-companion robot (Pepper): the walkmate_ros node.</description>
  <maintainer email="walkmate@localhost">walkmate</maintainer>
  <license>Proprietary</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2_ros</depend>
  <depend>topic_tools</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>visualization_msgs</depend>
</package>
