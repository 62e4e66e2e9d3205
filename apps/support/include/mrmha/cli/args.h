#pragma once
// A small, strict command-line parser for the mrmha tool and the experiment
// programs: every option is declared with its help text; unknown options,
// missing values and values that do not parse are errors (UsageError, exit
// status 2) that name the option.

#include <cstdint>
#include <functional>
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

/// Work that ran out of its time limit before it had any result to report (the route fields of a scene built
/// within --time-limit): exit status 3, as an unsolved plan's timeout.
class TimeLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `body` and returns its exit status; a UsageError prints "PROGRAM: message"
/// (and `usage`, when not empty) on stderr and returns 2, a TimeLimitError prints
/// "PROGRAM: message" and returns 3, any other exception prints "PROGRAM: message" and returns 1.
[[nodiscard]] int run_guarded(const std::string& program, const std::function<int()>& body,
                              const std::string& usage = "");

class Args {
 public:
  /// Declares an option taking a value ("--map FILE").
  void option(const std::string& name, const std::string& value_name, const std::string& help,
              std::optional<std::string> default_value = std::nullopt);
  /// Declares a flag ("--json"); an optional value may follow with '=' ("--json=out.json").
  void flag(const std::string& name, const std::string& help);

  /// Parses argv[first..]; throws UsageError.
  void parse(int argc, char** argv, int first);
  /// parse(); then, when --help was given, prints `usage`, the options and
  /// `epilogue` to standard output and returns true (the caller exits 0).
  [[nodiscard]] bool parse_help(int argc, char** argv, int first, const std::string& usage,
                                const std::string& epilogue = "");

  /// Whether --name is declared (an option or a flag).
  [[nodiscard]] bool declares(const std::string& name) const { return specs_.count(name) != 0; }
  /// Whether --name is declared as a flag.
  [[nodiscard]] bool is_flag(const std::string& name) const { return declares(name) && specs_.at(name).is_flag; }
  /// The default value of a declared option, if it has one.
  [[nodiscard]] std::optional<std::string> default_value(const std::string& name) const {
    return declares(name) ? specs_.at(name).default_value : std::nullopt;
  }
  /// Whether --name was given on the command line.
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::string str(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> flag_value(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name) const;
  /// A non-negative decimal integer that fits 64 bits (no sign, no spaces, no wrap-around).
  [[nodiscard]] std::uint64_t integer(const std::string& name) const;
  /// integer() within [min, max]: "option --NAME: must lie in [MIN, MAX], got VALUE" otherwise,
  /// so that a value is never narrowed silently (--threads 4294967297 is not 1 thread).
  [[nodiscard]] std::uint64_t integer(const std::string& name, std::uint64_t min, std::uint64_t max) const;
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
