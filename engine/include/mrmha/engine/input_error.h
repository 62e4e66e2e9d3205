#pragma once
// InputError: the one exception type for bad input files (Moving AI maps and
// scenarios, scene files, robot descriptions). what() reads
// "FILE:LINE: what is wrong"; LINE is 0 for problems with the file as a whole
// (missing, unreadable). The parts are kept for programs that format their own.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mrmha {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
        file_(std::move(file)),
        line_(line),
        message_(message) {}
  InputError(const std::filesystem::path& file, std::size_t line, const std::string& message)
      : InputError(file.string(), line, message) {}

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  /// The "what is wrong" part, without "FILE:LINE: ".
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

}  // namespace mrmha
