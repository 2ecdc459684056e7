#pragma once

#include <GL/osmesa.h>

#include <vector>

namespace augtask {

/// An off-screen OpenGL context (Mesa's OSMesa, software rendering; no display needed), made
/// current on the calling thread with an RGBA colour buffer of width×height pixels, 24-bit depth
/// and 8-bit stencil. MuJoCo's renderer then draws into its own off-screen framebuffer.
/// One context per thread; not copyable or movable.
class OsMesaContext {
 public:
  /// @throws std::runtime_error if width or height is not positive, OSMesa cannot create the
  ///   context or cannot make it current.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;  // width×height×4 (RGBA), bottom row first
  int width_;
  int height_;
};

}  // namespace augtask
