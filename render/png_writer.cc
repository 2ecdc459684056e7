#include "render/png_writer.h"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <memory>
#include <vector>

#include "core/output_file.h"

namespace augtask {
namespace {

// libpng reports errors by longjmp; keep the message for the exception.
struct PngErrorState {
  char message[256] = "";
};

void PngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", msg);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}

// Writes with libpng; returns false and fills `error` on failure. No C++ objects with
// destructors live across the setjmp.
bool WritePngFile(std::FILE* file, const unsigned char* rgb, int width, int height, int level,
                  png_bytep* rows, PngErrorState* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, PngError, PngWarning);
  if (png == nullptr) {
    std::snprintf(error->message, sizeof(error->message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  // Fast settings for rendered images (large flat areas): no filter and zlib's default
  // strategy at level 1. Measured on a 640x480 frame against the earlier SUB filter + Z_RLE:
  // deflate 2.5 vs 3.0 ms and 48 vs 87 kB (and no filter pass).
  png_set_compression_level(png, level);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  for (int r = 0; r < height; ++r) {
    rows[r] = const_cast<png_bytep>(rgb + static_cast<size_t>(r) * static_cast<size_t>(width) * 3);
  }
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              int compression_level) {
  // Temporary name, checked, renamed (core/output_file.h): never a partial PNG.
  std::unique_ptr<OutputFile> file;
  try {
    file = std::make_unique<OutputFile>(path, /*durable=*/false);  // frames: checked, no fsync
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (PNG)");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  PngErrorState error;
  if (!WritePngFile(file->get(), rgb, width, height, compression_level, rows.data(), &error)) {
    throw std::runtime_error(path + ": cannot write PNG: " + std::string(error.message));
  }
  try {
    file->Commit();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (PNG)");
  }
}

}  // namespace augtask
