#pragma once

#include <string>
#include <vector>

namespace augtask {

/// Files and folders (sim/ internal): whether `path` is a regular file / a folder; its folder
/// ("." for a bare name, "/" for a file at the root) and its last component.
namespace sim_files {
bool IsFile(const std::string& path);
bool IsDir(const std::string& path);
std::string DirName(const std::string& path);
std::string BaseName(const std::string& path);
}  // namespace sim_files

/// Where `package://NAME/...` mesh references are looked for, in order: the directories of
/// `extra` (the scenario's robot.package_dirs, the --package-path flag), then
/// $AUGTASK_PACKAGE_PATH, then $ROS_PACKAGE_PATH (each a ':'-separated list). A directory D
/// serves package NAME if D/NAME exists, or if D itself is named NAME.
std::vector<std::string> PackageSearchPath(const std::vector<std::string>& extra);

/// The processes' --package-path flag: puts `dirs` in front of $AUGTASK_PACKAGE_PATH for this
/// process, so that every later LoadMujocoModel looks there first. Call at set-up only.
void PrependPackagePath(const std::vector<std::string>& dirs);

/// Where a mesh reference of the URDF at `urdf_path` lies.
struct ResolvedMesh {
  std::string file;     ///< the file on disk; empty if not found
  std::string problem;  ///< why not found (names the package, or the file looked for)
};

/// Resolves `ref` (`package://NAME/REST`, `file://PATH`, or a path relative to the URDF):
/// package://NAME is looked for in `package_path` (PackageSearchPath), then from the URDF's own
/// location as ROS lays packages out (`.../share/NAME/...`, a colcon or catkin `src/NAME`): each
/// folder above the URDF that is named NAME, or that holds NAME/package.xml, is NAME's root.
ResolvedMesh ResolveMesh(const std::string& ref, const std::string& urdf_path,
                         const std::vector<std::string>& package_path);

}  // namespace augtask
