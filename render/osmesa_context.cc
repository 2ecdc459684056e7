#include "render/osmesa_context.h"

#include <stdexcept>
#include <string>

// Mesa's OSMesa keeps each framebuffer made by OSMesaMakeCurrent in a global list for the life of
// the process (480 bytes per context, in Mesa 22): tell LeakSanitizer (sanitizer builds, see
// AUGTASK_SANITIZE) that this is not ours. Without ASan the function is simply never called.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace augtask {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OSMesa: bad image size " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  // RGBA colour, 24-bit depth, 8-bit stencil, no accumulation buffer, no sharing.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
  buffer_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
}

OsMesaContext::~OsMesaContext() {
  // Unbind first: Mesa frees the framebuffer made by OSMesaMakeCurrent only when released.
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
}

}  // namespace augtask
