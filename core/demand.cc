#include "core/demand.h"

#include <cstring>
#include <stdexcept>

namespace augtask {
namespace internal {

void ThrowDemandFailed(const char* condition, const char* file, int line,
                       const std::string& message) {
  // core/NAME.cc rather than the build machine's absolute path.
  const char* slash = std::strrchr(file, '/');
  const char* name = slash != nullptr ? slash + 1 : file;
  throw std::invalid_argument(message + " [" + condition + " failed at core/" + name + ":" +
                              std::to_string(line) + "]");
}

}  // namespace internal
}  // namespace augtask
