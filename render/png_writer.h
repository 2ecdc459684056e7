#pragma once

#include <string>

namespace augtask {

/// Writes an 8-bit RGB image (width×height×3 bytes, top row first) as a PNG with libpng.
/// @param compression_level zlib level 0..9 (1: fast, the renderer's default).
/// @throws std::runtime_error naming the path if it cannot be opened or written.
void WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              int compression_level = 1);

}  // namespace augtask
