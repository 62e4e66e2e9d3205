#pragma once
// The output files of the mrmha tool's commands and of the experiment programs (--svg, --json, --html, --csv,
// --markdown FILE), in one place for all of them:
//
//  * check_outputs(): before any work starts, every output path is checked
//    (world::output_path_problem(): not a directory, its directory exists and is
//    writable), no two outputs name the same file, and no output is one of the
//    command's input files (--svg onto the scene would destroy it). An empty file
//    name is a usage error (exit 2), anything else an error (exit 1), each
//    "option --svg: PATH: what is wrong".
//  * OutputBatch: the outputs of one run are written each on its own, so that one
//    failed output (a full disk, a removed directory) does not prevent the
//    others; the failures are reported together afterwards (exit 1).
// Every file is written all or nothing (world::write_output_file(), through
// world::write_svg() and OutputStream).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/cli/args.h"

namespace mrmha::cli {

/// The options that name output files (those a command declares) and the ones that name inputs.
inline const std::vector<std::string> kOutputOptions = {"svg", "json", "html", "csv", "markdown"};
inline const std::vector<std::string> kInputOptions = {"scene", "robot", "footsteps", "plan", "pose", "map", "scen"};

/// One output file a command was asked to write.
struct OutputFile {
  std::string option;  // "svg", "json"
  std::string path;
};

/// The output files `args` names: the kOutputOptions given with a file (not '-' or
/// a bare --json flag, which mean standard output). Throws UsageError on an empty name.
[[nodiscard]] std::vector<OutputFile> output_files(const Args& args);

/// The checks at the top of this header; throws UsageError or std::runtime_error.
void check_outputs(const Args& args);

/// Whether `a` and `b` name the same file: the same inode when both exist, else the
/// same absolute path once symbolic links and '..' are resolved.
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

/// Outputs written each on its own (see the top of this header).
class OutputBatch {
 public:
  /// Runs `write`; an exception it throws is recorded (its what()), not propagated.
  void attempt(const std::function<void()>& write);
  /// Throws std::runtime_error with every recorded failure, one per line, if there was one.
  void finish() const;

 private:
  std::vector<std::string> failures_;
};

}  // namespace mrmha::cli
