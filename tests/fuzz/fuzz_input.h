#pragma once
// Shared by the fuzz targets: the readers take paths, so each input is written to a file in a
// private temporary folder made once per process (workers run in parallel, each its own).
#include <cstddef>
#include <cstdint>
#include <string>

#include "lampyris/core/error.h"

namespace lampyris::fuzz {

// The process's temporary folder (created on first use, removed at exit).
const std::string& workDir();
// Writes the bytes to workDir()/name, replacing what was there; returns the path.
std::string writeInput(const uint8_t* data, size_t size, const std::string& name);
// Copies every file of LAMPYRIS_FUZZ_DIR/<folder> into workDir(), so inputs can refer to them.
void copyAssets(const std::string& folder);
// With LAMPYRIS_FUZZ_VERBOSE set, prints whether the reader accepted the input (or why not):
// for checking what the seeds reach, e.g. `LAMPYRIS_FUZZ_VERBOSE=1 fuzz_ies corpus/ies/*`.
void note(const Error* refusal);
template <typename T>
void note(const Result<T>& r) {
  note(r.ok() ? nullptr : &r.error());
}
// A reader broke its own contract on an input it accepted: stop the fuzzer with this message.
[[noreturn]] void contractBroken(const std::string& what);

}  // namespace lampyris::fuzz
