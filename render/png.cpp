#include "render/png.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include <spng.h>

#include "core/util/atomic_file.h"
#include "core/util/input_error.h"

namespace nudge::render {
namespace {

struct ContextDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextDeleter>;

[[noreturn]] void Abort(const char* what, int code) {
  std::fprintf(stderr, "nudge: libspng %s failed: %s\n", what, spng_strerror(code));
  std::abort();
}

}  // namespace

std::string EncodePng(const Image& image, const PngOptions& options) {
  if (image.Empty() || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    std::fprintf(stderr, "nudge: EncodePng: empty or inconsistent image\n");
    std::abort();
  }
  Context ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) Abort("spng_ctx_new", SPNG_EMEM);
  int rc = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (rc) Abort("SPNG_ENCODE_TO_BUFFER", rc);
  rc = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.compression_level);
  if (rc) Abort("SPNG_IMG_COMPRESSION_LEVEL", rc);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width);
  ihdr.height = static_cast<std::uint32_t>(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  rc = spng_set_ihdr(ctx.get(), &ihdr);
  if (rc) Abort("spng_set_ihdr", rc);
  rc = spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                         SPNG_ENCODE_FINALIZE);
  if (rc) Abort("spng_encode_image", rc);
  std::size_t size = 0;
  int error = 0;
  void* data = spng_get_png_buffer(ctx.get(), &size, &error);
  if (!data) Abort("spng_get_png_buffer", error);
  std::string out(static_cast<const char*>(data), size);
  std::free(data);
  return out;
}

void WritePng(const std::filesystem::path& file, const Image& image, const PngOptions& options) {
  WriteFileAtomically(file, EncodePng(image, options));
}

Image DecodePng(const std::string& bytes, const std::string& file_name) {
  Context ctx(spng_ctx_new(0));
  if (!ctx) Abort("spng_ctx_new", SPNG_EMEM);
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
