<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>corridor_bringup</name>
  <version>0.2.0</version>
  <description>The run supervisor (sim.sh), the bag recorder and player, and the run report.</description>
  <maintainer email="dev@corridor-fisheye.invalid">Corridor fisheye team</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_python</buildtool_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>fisheye_camera</exec_depend>
  <exec_depend>corridor_world</exec_depend>
  <exec_depend>quad_dynamics</exec_depend>
  <exec_depend>fisheye_render</exec_depend>
  <exec_depend>vp_attitude</exec_depend>
  <exec_depend>setpoint_planner</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-dask</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-foxglove-sdk</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-mcap</exec_depend>
  <exec_depend>python3-rosbags</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <!-- pip: foxglove-sdk (requirements.txt); no rosdep key -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
