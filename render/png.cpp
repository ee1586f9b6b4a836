#include "render/png.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include <spng.h>

#include "core/util/atomic_file.h"
#include "core/util/demand.h"
#include "core/util/input_error.h"

namespace nudge::render {
namespace {

struct ContextDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextDeleter>;

/// The message of a libspng call that failed where it cannot on a consistent image.
std::string SpngFailed(const char* what, int code) {
  return std::string("libspng ") + what + " failed: " + spng_strerror(code);
}

}  // namespace

std::string EncodePng(const Image& image, const PngOptions& options) {
  NUDGE_DEMAND(!image.Empty() && image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4,
               "EncodePng: empty or inconsistent image");
  Context ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  NUDGE_DEMAND(ctx != nullptr, SpngFailed("spng_ctx_new", SPNG_EMEM));
  int rc = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  NUDGE_DEMAND(rc == 0, SpngFailed("SPNG_ENCODE_TO_BUFFER", rc));
  rc = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.compression_level);
  NUDGE_DEMAND(rc == 0, SpngFailed("SPNG_IMG_COMPRESSION_LEVEL", rc));
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width);
  ihdr.height = static_cast<std::uint32_t>(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  rc = spng_set_ihdr(ctx.get(), &ihdr);
  NUDGE_DEMAND(rc == 0, SpngFailed("spng_set_ihdr", rc));
  rc = spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                         SPNG_ENCODE_FINALIZE);
  NUDGE_DEMAND(rc == 0, SpngFailed("spng_encode_image", rc));
  std::size_t size = 0;
  int error = 0;
  void* data = spng_get_png_buffer(ctx.get(), &size, &error);
  NUDGE_DEMAND(data != nullptr, SpngFailed("spng_get_png_buffer", error));
  std::string out(static_cast<const char*>(data), size);
  std::free(data);
  return out;
}

void WritePng(const std::filesystem::path& file, const Image& image, const PngOptions& options) {
  WriteFileAtomically(file, EncodePng(image, options));
}

Image DecodePng(const std::string& bytes, const std::string& file_name) {
  Context ctx(spng_ctx_new(0));
  NUDGE_DEMAND(ctx != nullptr, SpngFailed("spng_ctx_new", SPNG_EMEM));
  // Limits against hostile files: 16k x 16k, 256 MB of chunks.
  spng_set_image_limits(ctx.get(), 16384, 16384);
  spng_set_chunk_limits(ctx.get(), 1u << 28, 1u << 28);
  const auto fail = [&](int rc) {
    return InputError(file_name, std::nullopt, "", std::string("not a readable PNG: ") + spng_strerror(rc));
  };
  int rc = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  if (rc) throw fail(rc);
  spng_ihdr ihdr{};
  rc = spng_get_ihdr(ctx.get(), &ihdr);
  if (rc) throw fail(rc);
  std::size_t size = 0;
  rc = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size);
  if (rc) throw fail(rc);
  Image image;
  image.width = static_cast<int>(ihdr.width);
  image.height = static_cast<int>(ihdr.height);
  image.rgba.resize(size);
  rc = spng_decode_image(ctx.get(), image.rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
  if (rc) throw fail(rc);
  return image;
}

Image ReadPng(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), std::nullopt, "", "cannot open the file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return DecodePng(bytes, file.string());
}

}  // namespace nudge::render
