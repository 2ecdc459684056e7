#define GL_GLEXT_PROTOTYPES  // glWindowPos2i (GL 1.4; libOSMesa exports it)
#include "render/overlay_painter.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace augtask {
namespace {

constexpr int kPad = 5;           // MuJoCo 2.2 draw_overlay's PAD
constexpr int kMaxOverlay = 500;  // mjMAXOVERLAY: longer text is cut, as there
constexpr int kFirstChar = 32;    // the printable ASCII range the font has
constexpr int kLastChar = 126;
constexpr int kRampSide = 16;  // 16 × 16 pixels: the 256 levels under the box's blend

// GL state for bitmaps and pixel copies into the off-screen buffer (MuJoCo's init2D, plus
// what mjr_render may leave on).
void Init2D(int width, int height) {
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_FOG);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_CULL_FACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

}  // namespace

OverlayPainter::OverlayPainter(const mjrContext& con) {
  const int bw = con.offWidth;
  const int bh = con.offHeight;
  if (bw < 64 || bh < 64) throw std::runtime_error("OverlayPainter: off-screen buffer too small");
  char_height_ = con.charHeight;
  int max_width = 1;
  for (int c = kFirstChar; c <= kLastChar; ++c) max_width = std::max(max_width, con.charWidth[c]);
  const int cell_w = max_width + 1;
  const int cell_h = char_height_ + 1;
  std::vector<unsigned char> pixels(static_cast<size_t>(bw) * static_cast<size_t>(bh) * 3);
  const mjrRect all = {0, 0, bw, bh};
  auto at = [&](int x, int y) { return pixels[(static_cast<size_t>(y) * bw + x) * 3]; };

  mjr_setBuffer(mjFB_OFFSCREEN, const_cast<mjrContext*>(&con));
  // Pass 0: the blend of the box over every level, and one character in the label grey.
  // Passes 1..: the font in white, as many characters a pass as fit above the ramp.
  int next = kFirstChar;
  for (int pass = 0; next <= kLastChar || pass == 0; ++pass) {
    Init2D(bw, bh);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<std::pair<int, std::array<int, 2>>> placed;  // character, its corner
    if (pass == 0) {
      unsigned char ramp[kRampSide * kRampSide * 3];
      for (int i = 0; i < kRampSide * kRampSide; ++i) {
        ramp[3 * i] = ramp[3 * i + 1] = ramp[3 * i + 2] = static_cast<unsigned char>(i);
      }
      mjr_drawPixels(ramp, nullptr, {0, 0, kRampSide, kRampSide}, &con);
      // draw_overlay's box: colour (0, 0, 0, 0.5), SRC_ALPHA / ONE_MINUS_SRC_ALPHA.
      mjr_rectangle({0, 0, kRampSide, kRampSide}, 0, 0, 0, 0.5f);
      Init2D(bw, bh);
      glColor4f(0.7f, 0.7f, 0.7f, 1);  // mjr_overlay's label colour
      glWindowPos2i(kRampSide + 2, 1);
      glCallList(con.baseFontNormal + 'M');
    } else {
      glColor4f(1, 1, 1, 1);
      for (int y = 1; y + cell_h <= bh && next <= kLastChar; y += cell_h) {
        for (int x = 1; x + cell_w <= bw && next <= kLastChar; x += cell_w) {
          glWindowPos2i(x, y);
          glCallList(con.baseFontNormal + next);
          placed.push_back({next++, {x, y}});
        }
      }
    }
    if (pass > 0 && placed.empty()) {
      throw std::runtime_error("OverlayPainter: no character fits the off-screen buffer");
    }
    mjr_readPixels(pixels.data(), nullptr, all, &con);
    if (pass == 0) {
      for (int i = 0; i < kRampSide * kRampSide; ++i) darken_[i] = at(i % kRampSide, i / kRampSide);
      grey_ = 0;
      for (int y = 1; y < 1 + char_height_; ++y) {
        for (int x = kRampSide + 2; x < kRampSide + 2 + con.charWidth['M']; ++x) {
          grey_ = std::max(grey_, at(x, y));
        }
      }
      continue;
    }
    for (const auto& [c, corner] : placed) {
      Glyph& g = glyphs_[c];
      g.width = con.charWidth[c];
      g.mask.assign(static_cast<size_t>(g.width) * char_height_, 0);
      for (int y = 0; y < char_height_; ++y) {
        for (int x = 0; x < g.width; ++x) {
          g.mask[static_cast<size_t>(y) * g.width + x] = at(corner[0] + x, corner[1] + y) > 127;
        }
      }
    }
  }
  mjr_restoreBuffer(&con);
}

int OverlayPainter::PaintColumn(int gridpos, int skip, unsigned char level, const char* text,
                                unsigned char* rgb, int width, int height) const {
  const int size = std::min(kMaxOverlay, static_cast<int>(std::strlen(text)));
  auto width_of = [&](char ch) {
    const int c = static_cast<unsigned char>(ch);
    return c >= kFirstChar && c <= kLastChar ? glyphs_[c].width : 0;
  };
  // The box: as many rows as lines (a trailing newline adds one), as wide as the widest.
  int rows = char_height_;
  int line = 0;
  int widest = 0;
  for (int i = 0; i < size; ++i) {
    if (text[i] != '\n') {
      line += width_of(text[i]);
      widest = std::max(widest, line);
    } else {
      rows += kPad + char_height_;
      line = 0;
    }
  }
  const int W = kPad + widest + 8;
  const int H = kPad + rows;
  int vx = skip + kPad;  // the box's lower-left corner, GL window coordinates (bottom up)
  int vy = height - 1 - kPad - H;
  if (gridpos == mjGRID_TOPRIGHT || gridpos == mjGRID_BOTTOMRIGHT) vx = width - skip - 1 - kPad - W;
  if (gridpos == mjGRID_BOTTOMLEFT || gridpos == mjGRID_BOTTOMRIGHT) vy = kPad;

  auto pixel = [&](int x, int y) {  // GL (x, y) in the top-row-first image
    return rgb + (static_cast<size_t>(height - 1 - y) * width + x) * 3;
  };
  for (int y = std::max(0, vy); y < std::min(height, vy + H); ++y) {
    for (int x = std::max(0, vx); x < std::min(width, vx + W); ++x) {
      unsigned char* p = pixel(x, y);
      p[0] = darken_[p[0]];
      p[1] = darken_[p[1]];
      p[2] = darken_[p[2]];
    }
  }
  // Lines from the top: raster position (3, H - row) in the box's pixels, which MuJoCo's
  // orthographic projection (0..W-1 over W pixels) rounds down to exactly that.
  int row = char_height_;
  int x = vx + 3;
  for (int i = 0; i < size; ++i) {
    const bool newline = text[i] == '\n';
    if (!newline) {
      const int c = static_cast<unsigned char>(text[i]);
      if (c >= kFirstChar && c <= kLastChar) {
        const Glyph& g = glyphs_[c];
        const int y0 = vy + H - row;
        for (int gy = 0; gy < char_height_; ++gy) {
          const int y = y0 + gy;
          if (y < 0 || y >= height) continue;
          for (int gx = 0; gx < g.width; ++gx) {
            if (!g.mask[static_cast<size_t>(gy) * g.width + gx] || x + gx < 0 || x + gx >= width) {
              continue;
            }
            unsigned char* p = pixel(x + gx, y);
            p[0] = p[1] = p[2] = level;
          }
        }
        x += g.width;
      }
    }
    if (newline || i == size - 1) {
      row += kPad + char_height_;
      x = vx + 3;
    }
  }
  return W - 2;
}

void OverlayPainter::Paint(int gridpos, const char* text, const char* text2, unsigned char* rgb,
                           int width, int height) const {
  if (width <= 0 || height <= 0) return;
  if (text2 != nullptr && text2[0] != '\0') {
    if (gridpos == mjGRID_TOPLEFT || gridpos == mjGRID_BOTTOMLEFT) {
      const int skip = PaintColumn(gridpos, 0, grey_, text, rgb, width, height);
      PaintColumn(gridpos, skip, white_, text2, rgb, width, height);
    } else {
      const int skip = PaintColumn(gridpos, 0, white_, text2, rgb, width, height);
      PaintColumn(gridpos, skip, grey_, text, rgb, width, height);
    }
  } else {
    PaintColumn(gridpos, 0, white_, text, rgb, width, height);
  }
}

}  // namespace augtask
