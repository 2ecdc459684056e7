#include "sim/package_path.h"

#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cstdlib>
#include <sstream>

namespace augtask {
using sim_files::BaseName;
using sim_files::DirName;
using sim_files::IsDir;
using sim_files::IsFile;
namespace {

void SplitInto(const char* list, std::vector<std::string>* out) {
  if (list == nullptr) return;
  std::stringstream in(list);
  std::string dir;
  while (std::getline(in, dir, ':')) {
    if (!dir.empty()) out->push_back(dir);
  }
}

// The folders above the URDF (its own folder first) that are package NAME's root.
std::vector<std::string> RootsAbove(const std::string& urdf_path, const std::string& name) {
  std::vector<std::string> roots;
  char real[PATH_MAX];
  if (realpath(DirName(urdf_path).c_str(), real) == nullptr) return roots;
  for (std::string dir = real;; dir = DirName(dir)) {
    if (BaseName(dir) == name) roots.push_back(dir);
    const std::string below = (dir == "/" ? "" : dir) + "/" + name;
    if (IsFile(below + "/package.xml")) roots.push_back(below);
    if (dir == "/" || dir.empty()) break;
  }
  return roots;
}

}  // namespace

namespace sim_files {
bool IsFile(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}
bool IsDir(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}
std::string DirName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? std::string("/") : path.substr(0, slash);
}
std::string BaseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace sim_files

std::vector<std::string> PackageSearchPath(const std::vector<std::string>& extra) {
  std::vector<std::string> dirs = extra;
  SplitInto(std::getenv("AUGTASK_PACKAGE_PATH"), &dirs);
  SplitInto(std::getenv("ROS_PACKAGE_PATH"), &dirs);
  return dirs;
}

void PrependPackagePath(const std::vector<std::string>& dirs) {
  if (dirs.empty()) return;
  std::string path;
  for (const std::string& d : dirs) path += (path.empty() ? "" : ":") + d;
  if (const char* old = std::getenv("AUGTASK_PACKAGE_PATH"); old != nullptr && old[0] != '\0') {
    path += std::string(":") + old;
  }
  setenv("AUGTASK_PACKAGE_PATH", path.c_str(), 1);
}

ResolvedMesh ResolveMesh(const std::string& ref, const std::string& urdf_path,
                         const std::vector<std::string>& package_path) {
  const std::string kPackage = "package://", kFile = "file://";
  if (ref.compare(0, kPackage.size(), kPackage) == 0) {
    const std::string rest = ref.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos) return {"", "no file after the package name"};
    const std::string name = rest.substr(0, slash), inside = rest.substr(slash + 1);
    std::vector<std::string> roots;
    for (const std::string& dir : package_path) {
      if (IsDir(dir + "/" + name)) roots.push_back(dir + "/" + name);
      if (BaseName(dir) == name) roots.push_back(dir);
    }
    for (const std::string& root : RootsAbove(urdf_path, name)) roots.push_back(root);
    for (const std::string& root : roots) {
      if (IsFile(root + "/" + inside)) return {root + "/" + inside, ""};
    }
    if (roots.empty()) {
      return {"", "package '" + name + "' not found (not above the URDF, nor in " +
                      "robot.package_dirs, --package-path, AUGTASK_PACKAGE_PATH, ROS_PACKAGE_PATH)"};
    }
    return {"", "not in package '" + name + "' at " + roots.front()};
  }
  std::string path = ref.compare(0, kFile.size(), kFile) == 0 ? ref.substr(kFile.size()) : ref;
  if (!path.empty() && path[0] != '/') path = DirName(urdf_path) + "/" + path;
  if (IsFile(path)) return {path, ""};
  return {"", "no file " + path};
}

}  // namespace augtask
