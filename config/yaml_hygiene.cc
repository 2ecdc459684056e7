#include "config/yaml_hygiene.h"

#include <cstdio>
#include <map>
#include <stdexcept>

namespace augtask {
namespace {

class Walker {
 public:
  explicit Walker(const std::string& file) : file_(file) {}

  void Walk(const YAML::Node& node, const std::string& path, int depth) {
    if (++nodes_ > kMaxYamlNodes) {
      Fail(path, node, "the file has more than " + std::to_string(kMaxYamlNodes) +
                           " values (aliases counted where they are used)");
    }
    if (depth > kMaxYamlDepth) {
      Fail(path, node, "nests more than " + std::to_string(kMaxYamlDepth) + " levels deep");
    }
    if (node.IsScalar()) {
      CheckText(node.Scalar(), path, node);
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        Walk(node[i], path + "[" + std::to_string(i) + "]", depth + 1);
      }
    } else if (node.IsMap()) {
      std::map<std::string, int> line_of;  // key -> its first line
      for (const auto& entry : node) {
        std::string key = "(a complex key)";
        if (entry.first.IsScalar()) {
          key = entry.first.Scalar();
          CheckText(key, Join(path, "") + "(a key)", entry.first);
          const int line = entry.first.Mark().line + 1;
          const auto [it, fresh] = line_of.emplace(key, line);
          if (!fresh) {
            throw std::runtime_error(file_ + ": key '" + Join(path, key) +
                                     "' is given twice: lines " + std::to_string(it->second) +
                                     " and " + std::to_string(line));
          }
        } else {
          Walk(entry.first, Join(path, key), depth + 1);
        }
        Walk(entry.second, Join(path, key), depth + 1);
      }
    }
  }

 private:
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : key.empty() ? path + "." : path + "." + key;
  }

  [[noreturn]] void Fail(const std::string& path, const YAML::Node& node,
                         const std::string& problem) const {
    const std::string where = node.Mark().is_null() ? std::string()
                                                    : " (line " + std::to_string(node.Mark().line + 1) + ")";
    throw std::runtime_error(file_ + ": key '" + (path.empty() ? "(top level)" : path) + "'" +
                             where + ": " + problem);
  }

  void CheckText(const std::string& text, const std::string& path, const YAML::Node& node) {
    if (text.size() > kMaxScalarBytes) {
      Fail(path, node, "a value of " + std::to_string(text.size()) +
                           " bytes, above the limit of " + std::to_string(kMaxScalarBytes) +
                           " bytes for one value");
    }
    const std::size_t bad = FirstInvalidUtf8(text);
    if (bad != std::string::npos) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
      Fail(path, node, std::string("not valid UTF-8 text (byte ") + byte + " at offset " +
                           std::to_string(bad) + "; the scenario must be UTF-8)");
    }
  }

  const std::string& file_;
  std::size_t nodes_ = 0;
};

}  // namespace

void CheckYamlHygiene(const YAML::Node& root, const std::string& file) {
  Walker(file).Walk(root, "", 0);
}

bool IsSafeFileName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char c : name) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && c != '_' && c != '.' && c != '-') return false;
  }
  const char first = name[0];
  return first != '_' && first != '.' && first != '-';
}

std::size_t FirstInvalidUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    std::size_t length = 0;
    unsigned cp = 0, min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2, cp = c & 0x1F, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, cp = c & 0x0F, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, cp = c & 0x07, min = 0x10000;
    } else {
      return i;
    }
    if (i + length > n) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += length;
  }
  return std::string::npos;
}

}  // namespace augtask
