<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pcl_isomatch</name>
  <version>0.1.0</version>
  <description>
    Isometry-invariant matching and retrieval of point set surfaces for the Point Cloud Library:
    geodesic distance matrices over farthest-point-sampled reference points, one histogram per
    row, compared by exact minimum-weight bipartite matching (Ruggeri and Saupe, 3DOR 2008).
  </description>
  <maintainer email="maintainers@pcl-isomatch.invalid">pcl_isomatch maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <!-- Dependencies are named by their Debian 12 packages, the same list that
       scripts/install_dependencies.sh installs; no ROS package is needed. -->
  <depend>libpcl-dev</depend>
  <depend>libflann-dev</depend>
  <depend>libeigen3-dev</depend>
  <!-- Spectra's shift-invert Lanczos gives the Laplace–Beltrami eigenpairs (a build dependency:
       header only, used by the library's sources, not by its installed headers). -->
  <build_depend>libspectra-dev</build_depend>

  <test_depend>libgtest-dev</test_depend>
  <!-- Boost.Graph's Dijkstra is the independent oracle of the shortest-path tests. -->
  <test_depend>libboost-graph-dev</test_depend>
  <!-- LEMON's min-cost flow is the independent oracle of the assignment solver's test. -->
  <test_depend>liblemon-dev</test_depend>
  <!-- clang-format 14 checks that the sources follow .clang-format. -->
  <test_depend>clang-format-14</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
