#pragma once

// A cheap pre-scan of a URDF's XML before any XML parser sees it (urdfdom's TinyXML and
// tinyxml2 recurse once per nesting level, urdfdom keeps every link): the nesting depth and the
// number of links and joints are bounded (docs/security.md). Not installed.

#include <string>

namespace augtask {

inline constexpr int kMaxUrdfDepth = 64;      // a URDF needs about 6 (robot/link/visual/...)
inline constexpr int kMaxUrdfLinks = 4096;    // published arms: 10-60
inline constexpr int kMaxUrdfJoints = 4096;

/// Scans the tags of `xml` (comments, CDATA, declarations and quoted attributes skipped) and
/// throws std::runtime_error "SOURCE: the URDF nests elements more than 64 deep (at byte B)",
/// "... has more than 4096 <link> elements" (or <joint>) when a bound is passed. It does not
/// check that the XML is well formed (the parser does that afterwards).
void CheckUrdfShape(const std::string& xml, const std::string& source);

/// The URDF file read with ReadBoundedFile (at most kMaxUrdfBytes, a regular file) and checked
/// by CheckUrdfShape.
std::string ReadUrdfFile(const std::string& path);

}  // namespace augtask
