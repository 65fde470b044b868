<launch>
  <!-- A recorded walk (written by walkmate-bench run with its bag option) replayed through the
       node on the bag's clock. The node runs as walkmate-bench's blend controller does: unlocked,
       the planner inline with the bench's seed (the scenario's seed + 1) and budget, the bag's
       per-laser scans; a cycle uses the messages stamped 0.2 s of bag time before it, so that
       what the network delays does not change its input. -->
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="start_delay" default="3"/>   <!-- s after advertising, before the clock starts -->
  <arg name="planning_seed" default="0"/>
  <arg name="start_locked" default="false"/>
  <arg name="config_file" default=""/>
  <param name="/use_sim_time" value="true"/>
  <include file="$(dirname)/walkmate.launch">
    <arg name="config_file" value="$(arg config_file)"/>
    <arg name="laser_input" value="per_laser"/>
    <arg name="start_locked" value="$(arg start_locked)"/>
    <arg name="step_delay" value="0.2"/>
    <arg name="inline_planning" value="true"/>
    <arg name="planning_seed" value="$(arg planning_seed)"/>
    <arg name="planning_time_budget" value="0.1"/>
    <arg name="require_route" value="true"/>
  </include>
  <node pkg="rosbag" type="play" name="player" args="--clock --queue=10000 -d $(arg start_delay) -r $(arg rate) $(arg bag)" required="true"/>
</launch>
