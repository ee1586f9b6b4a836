#pragma once
// PNG files through libspng: 8-bit RGBA written, any PNG libspng decodes read back as
// 8-bit RGBA. Encoding is the costly part of a picture (zlib), so the default level is a
// fast one.

#include <filesystem>
#include <string>

#include "render/image.h"

namespace nudge::render {

struct PngOptions {
  int compression_level = 3;  ///< zlib level, 0 (none) to 9 (smallest, slowest)
};

/// The PNG file's bytes. Aborts on an empty image.
std::string EncodePng(const Image& image, const PngOptions& options = {});
/// Writes EncodePng(image) to `file` atomically (core/util/atomic_file.h); throws
/// std::filesystem::filesystem_error naming the file when that fails.
void WritePng(const std::filesystem::path& file, const Image& image, const PngOptions& options = {});

/// Decodes PNG bytes; throws nudge::InputError naming `file_name` when they are not a PNG
/// libspng can read.
Image DecodePng(const std::string& bytes, const std::string& file_name = "png");
/// Reads a PNG file; throws nudge::InputError naming it when it is missing or malformed.
Image ReadPng(const std::filesystem::path& file);

}  // namespace nudge::render
