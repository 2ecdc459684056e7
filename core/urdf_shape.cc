#include "core/urdf_shape.h"

#include <cstring>
#include <stdexcept>

#include "core/bounded_file.h"

namespace augtask {
namespace {

// The position after the first `end` at or after `from`, or npos.
std::size_t After(const std::string& xml, std::size_t from, const char* end) {
  const std::size_t at = xml.find(end, from);
  return at == std::string::npos ? at : at + std::strlen(end);
}

bool NameIs(const std::string& xml, std::size_t at, const char* name) {
  const std::size_t n = std::strlen(name);
  if (xml.compare(at, n, name) != 0) return false;
  const char next = at + n < xml.size() ? xml[at + n] : '\0';
  return next == '>' || next == '/' || next == ' ' || next == '\t' || next == '\n' ||
         next == '\r';
}

}  // namespace

void CheckUrdfShape(const std::string& xml, const std::string& source) {
  auto fail = [&](const std::string& problem) {
    throw std::runtime_error(source + ": the URDF " + problem);
  };
  int depth = 0, links = 0, joints = 0;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const std::size_t start = i;
    if (xml.compare(i, 4, "<!--") == 0) {
      i = After(xml, i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = After(xml, i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = After(xml, i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0) {
      i = After(xml, i + 2, ">");  // a DOCTYPE (an internal subset's '>' ends it early: harmless)
    } else if (xml.compare(i, 2, "</") == 0) {
      if (depth > 0) --depth;
      i = After(xml, i + 2, ">");
    } else {
      // A start tag: to its '>', skipping quoted attribute values.
      if (NameIs(xml, i + 1, "link") && ++links > kMaxUrdfLinks) {
        fail("has more than " + std::to_string(kMaxUrdfLinks) + " <link> elements");
      }
      if (NameIs(xml, i + 1, "joint") && ++joints > kMaxUrdfJoints) {
        fail("has more than " + std::to_string(kMaxUrdfJoints) + " <joint> elements");
      }
      char quote = '\0';
      for (++i; i < xml.size(); ++i) {
        const char c = xml[i];
        if (quote != '\0') {
          if (c == quote) quote = '\0';
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (i >= xml.size()) break;  // unterminated: the parser reports it
      const bool empty_element = xml[i - 1] == '/';
      ++i;
      if (!empty_element && ++depth > kMaxUrdfDepth) {
        fail("nests elements more than " + std::to_string(kMaxUrdfDepth) +
             " deep (at byte " + std::to_string(start) + ")");
      }
    }
    if (i == std::string::npos) break;
  }
}

std::string ReadUrdfFile(const std::string& path) {
  std::string xml = ReadBoundedFile(path, kMaxUrdfBytes, "URDF");
  CheckUrdfShape(xml, path);
  return xml;
}

}  // namespace augtask
