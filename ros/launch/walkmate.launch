<launch>
  <!-- walkmate on Pepper: naoqi_driver's topics in (driver_ns), /cmd_vel out.
       Localisation (TF map -> odom) comes from a localiser (amcl, ...); naoqi_driver gives
       odom -> base_footprint. See README "Run it on Pepper". -->
  <arg name="config_file" default=""/>      <!-- the planner configuration (config/walkmate.yaml); empty: defaults -->
  <arg name="map_yaml" default=""/>         <!-- a map_server YAML; empty: the /map topic -->
  <arg name="mode" default=""/>     <!-- assisted, non_assisted or follow; empty: the config file's mode -->
  <arg name="driver_ns" default="/naoqi_driver"/>
  <arg name="laser_input" default="merged"/> <!-- merged: naoqi_driver's /laser; per_laser: laser/front, left, right -->
  <arg name="start_locked" default="true"/> <!-- motion locked until the therapist calls ~lock false -->
  <arg name="step_delay" default="0.0"/>    <!-- s: a cycle uses the messages stamped up to now - step_delay -->
  <arg name="inline_planning" default="false"/>
  <arg name="planning_seed" default="0"/>
  <arg name="planning_time_budget" default="0.0"/>
  <arg name="require_route" default="false"/>
  <node pkg="walkmate" type="walkmate_ros" name="walkmate" output="screen" required="true">
    <param name="config_file" value="$(arg config_file)"/>
    <param name="map_yaml" value="$(arg map_yaml)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="driver_ns" value="$(arg driver_ns)"/>
    <param name="laser_input" value="$(arg laser_input)"/>
    <param name="start_locked" value="$(arg start_locked)"/>
    <param name="step_delay" value="$(arg step_delay)"/>
    <param name="inline_planning" value="$(arg inline_planning)"/>
    <param name="planning_seed" value="$(arg planning_seed)"/>
    <param name="planning_time_budget" value="$(arg planning_time_budget)"/>
    <param name="require_route" value="$(arg require_route)"/>
  </node>
</launch>
