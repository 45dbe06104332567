<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>fisheye_render</name>
  <version>0.1.0</version>
  <description>POV-Ray corridor world and the downward equidistant fisheye camera.</description>
  <maintainer email="dev@corridor-fisheye.invalid">Corridor fisheye team</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_python</buildtool_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>povray</exec_depend>
  <exec_depend>fisheye_camera</exec_depend>
  <exec_depend>corridor_world</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>quad_dynamics</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
