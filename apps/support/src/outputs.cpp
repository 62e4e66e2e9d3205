#include "mrmha/cli/outputs.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "mrmha/cli/data_files.h"
#include "mrmha/world/output_file.h"

namespace mrmha::cli {
namespace {

namespace fs = std::filesystem;

/// The input files `args` names (given, or the data-file defaults that exist).
std::vector<OutputFile> input_files(const Args& args) {
  std::vector<OutputFile> out;
  for (const std::string& name : kInputOptions) {
    if (!args.declares(name)) continue;
    try {
      if (args.has(name) || args.default_value(name)) out.push_back({name, data_option(args, name)});
    } catch (const std::exception&) {
      // A default data file that is not found: its loader reports it.
    }
  }
  return out;
}

bool is_special(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  return fs::exists(st) && !fs::is_regular_file(st);
}

}  // namespace

std::vector<OutputFile> output_files(const Args& args) {
  std::vector<OutputFile> out;
  for (const std::string& name : kOutputOptions) {
    if (!args.declares(name) || !args.has(name)) continue;
    const std::optional<std::string> path = args.is_flag(name) ? args.flag_value(name) : args.str(name);
    if (!path || *path == "-") continue;  // standard output
    if (path->empty()) throw UsageError("option --" + name + ": an empty file name");
    out.push_back({name, *path});
  }
  return out;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca == cb;
}

void check_outputs(const Args& args) {
  const std::vector<OutputFile> outputs = output_files(args);
  if (outputs.empty()) return;
  const std::vector<OutputFile> inputs = input_files(args);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& o = outputs[i];
    const std::string where = "option --" + o.option + ": " + o.path + ": ";
    if (const auto problem = world::output_path_problem(o.path)) throw std::runtime_error(where + *problem);
    for (const OutputFile& in : inputs) {
      if (same_file(o.path, in.path)) {
        throw std::runtime_error(where + "is the input file of --" + in.option +
                                 (in.path == o.path ? std::string() : " (" + in.path + ")") +
                                 "; writing it would destroy the input");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!is_special(o.path) && same_file(o.path, outputs[j].path))
        throw std::runtime_error(where + "is also the file of --" + outputs[j].option);
    }
  }
}

void OutputBatch::attempt(const std::function<void()>& write) {
  try {
    write();
  } catch (const std::exception& e) {
    failures_.emplace_back(e.what());
  }
}

void OutputBatch::finish() const {
  if (failures_.empty()) return;
  std::string text = failures_.front();
  for (std::size_t i = 1; i < failures_.size(); ++i) text += "\n" + failures_[i];
  throw std::runtime_error(text);
}

}  // namespace mrmha::cli
