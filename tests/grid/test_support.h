#pragma once
// Shared helpers of the test_grid program.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "mrmha/grid/movingai.h"

namespace mrmha::grid::test {

inline std::filesystem::path movingai_dir() { return std::filesystem::path(MRMHA_DATA_DIR) / "movingai"; }

/// A fresh directory per test (tests may run in parallel under ctest -j),
/// removed when the object goes away.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "mrmha_test_grid_";
    if (info != nullptr) name += std::string(info->test_suite_name()) + "_" + info->name() + "_";
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    name += std::to_string(std::random_device{}());
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// Writes `contents` byte for byte to a file in the directory; returns its path.
  [[nodiscard]] std::filesystem::path write(const std::string& file_name, std::string_view contents) const {
    auto p = path_ / file_name;
    std::ofstream out(p, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// The what() of the ParseError `f` throws, or a note that it threw none.
template <class F>
std::string parse_error_of(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("unexpected exception (not ParseError): ") + e.what();
  }
  return "no exception";
}

}  // namespace mrmha::grid::test
