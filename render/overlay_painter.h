#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace augtask {

/// MuJoCo's text overlay (mjr_overlay: a half-dark box with one or two columns of text)
/// painted on the CPU into a read-back RGB image, pixel for pixel as mjr_overlay draws it.
///
/// Why: mjr_overlay draws each character as a glBitmap from a display list, which Mesa
/// turns into a textured draw per call; three overlays cost about 1.5 ms of a frame at
/// 640x480 in llvmpipe, painting them here about 0.1 ms (docs/validation.md "Rendering").
///
/// How it stays the same picture: the constructor draws every character of MuJoCo's normal
/// font once with MuJoCo's own display lists and reads the bitmaps back, and measures the
/// box's blend (colour (0, 0, 0, 0.5) over each of the 256 levels) in the same GL; Paint()
/// then lays out the boxes and lines exactly as mjr_overlay does (MuJoCo 2.2's
/// draw_overlay: 5-pixel padding, raster position (3, H - row) in the box, characters
/// advancing by their width). Test Multisamples/OverlayPainterTest.* compares both, byte
/// for byte, for six overlays in every corner, with and without multisampling. Over an
/// antialiased edge of a multisampled frame MuJoCo blends the box per sample before the
/// resolve and this after it: such pixels may differ by 1 level. Bytes outside printable
/// ASCII advance by 0 here (MuJoCo reads past its width table for bytes >= 127).
class OverlayPainter {
 public:
  /// Captures the font and the blend with `con`'s off-screen buffer (its content is lost).
  /// Precondition: `con` was made with mjr_makeContext, its GL context is current and its
  /// off-screen buffer is at least 64x64.
  explicit OverlayPainter(const mjrContext& con);

  /// mjr_overlay(mjFONT_NORMAL, gridpos, {0, 0, width, height}, text, text2) painted into
  /// `rgb` (width × height × 3 bytes, top row first). text2 may be nullptr.
  void Paint(int gridpos, const char* text, const char* text2, unsigned char* rgb, int width,
             int height) const;

 private:
  struct Glyph {
    int width = 0;
    std::vector<unsigned char> mask;  // width × char_height_, bottom row first (as glBitmap)
  };

  // MuJoCo's draw_overlay for one column; returns its width minus 2 (the next column's skip).
  int PaintColumn(int gridpos, int skip, unsigned char level, const char* text, unsigned char* rgb,
                  int width, int height) const;

  int char_height_ = 0;
  std::array<Glyph, 128> glyphs_{};
  std::array<unsigned char, 256> darken_{};  // a level under the box's (0, 0, 0, 0.5) blend
  unsigned char white_ = 255;                // the levels of text colour 1.0 and 0.7
  unsigned char grey_ = 178;
};

}  // namespace augtask
