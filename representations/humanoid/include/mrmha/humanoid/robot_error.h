#pragma once
// RobotError: every problem with a robot's input files (URDF, its meshes, the
// robot description YAML) is thrown as a RobotError whose what() reads
// "FILE:LINE: what is wrong". LINE counts from 1; LINE 0 stands for the file as
// a whole (it cannot be opened, it is not valid XML without a position, a mesh
// file has no triangles). Misuse of the API (an index out of range, a
// configuration of the wrong size) throws std::invalid_argument instead.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mrmha::humanoid {

class RobotError : public std::runtime_error {
 public:
  RobotError(std::string file, std::size_t line, const std::string& message);
  RobotError(const std::filesystem::path& file, std::size_t line, const std::string& message)
      : RobotError(file.string(), line, message) {}

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  /// The "what is wrong" part, without "FILE:LINE: ".
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

}  // namespace mrmha::humanoid
