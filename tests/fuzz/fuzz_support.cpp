#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "core/util/input_error.h"
#include "core/util/isolated_call.h"

namespace nudge::fuzz {
namespace {

constexpr const char* kBoxObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
    "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

void WriteText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

std::string BoxStl() {
  // The OBJ cube above as ASCII STL (same corners and winding).
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[12][3] = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                        {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}};
  std::string out = "solid box\n";
  for (const auto& t : f) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const double* p = v[t[k] - 1];
      out += "   vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
             std::to_string(p[2]) + "\n";
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid box\n";
}

std::filesystem::path g_scratch;

void RemoveScratch() {
  std::error_code ec;
  if (!g_scratch.empty()) std::filesystem::remove_all(g_scratch, ec);
}

}  // namespace

const std::filesystem::path& ScratchDir() {
  if (!g_scratch.empty()) return g_scratch;
  SetParserIsolation(false);
  std::error_code ec;
  std::filesystem::path base = "/dev/shm";
  if (!std::filesystem::is_directory(base, ec)) base = std::filesystem::temp_directory_path();
  std::string pattern = (base / "nudge-fuzz-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror("fuzz: mkdtemp");
    std::abort();
  }
  g_scratch = pattern;
  std::atexit(&RemoveScratch);
  WriteText(g_scratch / "box.obj", kBoxObj);
  WriteText(g_scratch / "box.stl", BoxStl());
  return g_scratch;
}

std::filesystem::path WriteScratchFile(const std::string& name, const std::uint8_t* data,
                                       std::size_t size) {
  const std::filesystem::path file = ScratchDir() / name;
  WriteText(file, std::string(reinterpret_cast<const char*>(data), size));
  return file;
}

void CheckException(std::exception_ptr error, const char* target) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError&) {
    return;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: an exception other than InputError escaped: %s\n", target, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: a non-std exception escaped\n", target);
  }
  std::abort();
}

}  // namespace nudge::fuzz
