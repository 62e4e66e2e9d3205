// libFuzzer target: mesh files (robot::load_mesh, assimp behind it). The loader reads
// files, so each input is written to a temporary file; its first byte picks the
// extension (assimp chooses the importer by it): .stl, .dae, .obj or .ply.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mrmha/robot/mesh.h"

#include "fuzz_common.h"

namespace {
std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("mrmha_fuzz_mesh_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static constexpr const char* kExt[] = {".stl", ".dae", ".obj", ".ply"};
  const std::filesystem::path file = temp_dir() / (std::string("input") + kExt[data[0] % 4]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  mrmha::fuzz::expect_input_error_only([&] { (void)mrmha::robot::load_mesh(file); });
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
