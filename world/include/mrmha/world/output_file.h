#pragma once
// Output files (SVG drawings, JSON reports) written so that none is ever lost or
// left half-written without an error:
//
//  * output_path_problem(): the checks a command makes on an output path before
//    its work starts (an existing directory, a missing or unwritable directory),
//    so that an hour of planning does not end in "cannot open for writing".
//  * write_output_file(): the whole text is written to a temporary file in the
//    target's directory (".NAME.tmp-XXXXXX"), flushed to the disk (fsync), closed
//    and renamed onto the target: the target then holds either the new text or
//    what it held before, never a part. Every system call is checked; a failure
//    (a full disk, a file size limit, a read-only file system) is an OutputError
//    "PATH: cannot write: REASON" with the errno text, and the temporary file is
//    removed. An existing target that is not a regular file (/dev/null, a FIFO,
//    /dev/stdout) is written in place (renaming onto a device would replace it),
//    with the same checks. A symbolic link is followed: its target is replaced.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mrmha::world {

/// An output file could not be written; what() is "PATH: cannot write: REASON".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What is wrong with `path` as an output file, or nullopt: an empty path, an
/// existing directory, a directory part that does not exist or is not a
/// directory, or a directory this process cannot write into. Nothing is created.
[[nodiscard]] std::optional<std::string> output_path_problem(const std::filesystem::path& path);

/// Writes `content` to `path` as described at the top of this header; throws OutputError.
void write_output_file(const std::filesystem::path& path, std::string_view content);

}  // namespace mrmha::world
