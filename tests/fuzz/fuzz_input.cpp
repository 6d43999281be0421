#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace lampyris::fuzz {

namespace {
struct TempDir {
  std::string path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "lampyris-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) contractBroken("cannot create a temporary folder");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

const std::string& workDir() {
  static TempDir dir;
  return dir.path;
}

std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::string path = workDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) contractBroken("cannot write " + path);
  return path;
}

void copyAssets(const std::string& folder) {
  const std::filesystem::path from = std::filesystem::path(LAMPYRIS_FUZZ_DIR) / folder;
  for (const auto& entry : std::filesystem::directory_iterator(from))
    std::filesystem::copy_file(entry.path(), std::filesystem::path(workDir()) / entry.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
}

void note(const Error* refusal) {
  static const bool verbose = std::getenv("LAMPYRIS_FUZZ_VERBOSE") != nullptr;
  if (!verbose) return;
  if (refusal)
    std::fprintf(stderr, "fuzz: refused: %s\n", refusal->toString().c_str());
  else
    std::fprintf(stderr, "fuzz: accepted\n");
}

void contractBroken(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace lampyris::fuzz
