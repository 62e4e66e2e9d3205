#pragma once
// A small, strict command-line parser for the mrmha tool: every option is
// declared with its help text; unknown options, missing values and values that
// do not parse are errors that name the option.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrmha::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// Declares an option taking a value ("--map FILE").
  void option(const std::string& name, const std::string& value_name, const std::string& help,
              std::optional<std::string> default_value = std::nullopt);
  /// Declares a flag ("--json"); an optional value may follow with '=' ("--json=out.json").
  void flag(const std::string& name, const std::string& help);

  /// Parses argv[first..]; throws UsageError.
  void parse(int argc, char** argv, int first);

  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::string str(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> flag_value(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name) const;
  [[nodiscard]] std::uint64_t integer(const std::string& name) const;
  [[nodiscard]] std::string help() const;

 private:
  struct Spec {
    std::string value_name;
    std::string help;
    std::optional<std::string> default_value;
    bool is_flag = false;
  };
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::optional<std::string>> flags_;
};

}  // namespace mrmha::cli
