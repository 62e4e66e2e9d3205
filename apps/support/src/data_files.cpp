#include "mrmha/cli/data_files.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace mrmha::cli {
namespace {

namespace fsys = std::filesystem;

/// <exe>/../share/mrmha, or empty when the executable's path is unknown.
fsys::path installed_data_dir() {
  std::error_code ec;
  const fsys::path exe = fsys::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path().parent_path() / "share" / "mrmha";
}

}  // namespace

std::string find_data_file(const std::string& relative) {
  std::vector<fsys::path> tried;
  const auto exists = [&tried](const fsys::path& p) {
    std::error_code ec;
    const fsys::path shown = fsys::absolute(p, ec);
    tried.push_back(ec ? p : shown);
    return fsys::is_regular_file(p, ec);
  };
  const char* env = std::getenv("MRMHA_DATA_DIR");
  if (env != nullptr && *env != '\0' && exists(fsys::path(env) / relative))
    return (fsys::path(env) / relative).string();
  if (exists(relative)) return relative;
  const fsys::path installed = installed_data_dir();
  if (!installed.empty() && exists(installed / relative)) return (installed / relative).string();
  std::string places;
  for (const fsys::path& p : tried) places += (places.empty() ? "" : ", ") + p.string();
  throw std::runtime_error(relative + ": data file not found (looked at " + places +
                           (env == nullptr || *env == '\0' ? "; MRMHA_DATA_DIR is not set" : "") +
                           "): run from the repository root, set MRMHA_DATA_DIR, or give the path");
}

std::string data_option(const Args& args, const std::string& name) {
  return args.has(name) ? args.str(name) : find_data_file(args.str(name));
}

}  // namespace mrmha::cli
