#pragma once
// Shared pieces of the fuzz targets in tests/fuzz/ (each *_fuzz.cpp defines
// LLVMFuzzerTestOneInput): a private scratch folder per process holding two small valid
// meshes that fuzzed scenes and .cfg files may reference, a way to write the input as a
// file there, and the rule every target applies to what the code under test throws.
//
// The rule: nudge::InputError is the documented answer to bad input and is fine; any other
// exception escaping the readers is a bug (the CLI would report it as an internal error
// rather than naming file, line and key), so the target aborts and the fuzzer records the
// input as a crash.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>

namespace nudge::fuzz {

/// The scratch folder (created on first use, removed at exit): contains box.obj (a closed
/// unit cube, OBJ) and box.stl (the same cube, ASCII STL). Its first use also turns parser
/// isolation off (core/util/isolated_call.h): the targets fuzz assimp and yaml-cpp in their own
/// process, where the fuzzer sees coverage, crashes and hangs.
const std::filesystem::path& ScratchDir();

/// Writes data to ScratchDir()/name, replacing it, and returns the path.
std::filesystem::path WriteScratchFile(const std::string& name, const std::uint8_t* data,
                                       std::size_t size);

/// Called with the exception a reader threw (from inside a catch block): returns for an
/// InputError, prints and aborts for anything else.
void CheckException(std::exception_ptr error, const char* target);

}  // namespace nudge::fuzz
