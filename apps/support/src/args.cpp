#include "mrmha/cli/args.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>

namespace mrmha::cli {

int run_guarded(const std::string& program, const std::function<int()>& body, const std::string& usage) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n%s", program.c_str(), e.what(), usage.c_str());
    return 2;
  } catch (const TimeLimitError& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 1;
  }
}

void Args::option(const std::string& name, const std::string& value_name, const std::string& help,
                  std::optional<std::string> default_value) {
  order_.push_back(name);
  specs_[name] = Spec{value_name, help, std::move(default_value), false};
}

void Args::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, std::nullopt, true};
}

void Args::parse(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "' (options start with --)");
    std::optional<std::string> inline_value;
    if (const auto eq = a.find('='); eq != std::string::npos) {
      inline_value = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    const std::string name = a.substr(2);
    const auto it = specs_.find(name);
    if (it == specs_.end()) throw UsageError("unknown option --" + name);
    if (it->second.is_flag) {
      flags_[name] = inline_value;
      continue;
    }
    if (inline_value) {
      values_[name] = *inline_value;
    } else {
      if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value (" + it->second.value_name + ")");
      values_[name] = argv[++i];
    }
  }
}

bool Args::parse_help(int argc, char** argv, int first, const std::string& usage, const std::string& epilogue) {
  parse(argc, argv, first);
  if (!has("help")) return false;
  std::cout << usage << "\n" << help() << epilogue;
  return true;
}

bool Args::has(const std::string& name) const { return values_.count(name) != 0 || flags_.count(name) != 0; }

std::string Args::str(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  const auto& spec = specs_.at(name);
  if (spec.default_value) return *spec.default_value;
  throw UsageError("option --" + name + " is required");
}

std::optional<std::string> Args::flag_value(const std::string& name) const {
  const auto it = flags_.find(name);
  return it == flags_.end() ? std::nullopt : it->second;
}

double Args::number(const std::string& name) const {
  const std::string v = str(name);
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || std::isspace(static_cast<unsigned char>(v[0])) != 0 || end != v.c_str() + v.size() || errno != 0 ||
      !std::isfinite(d)) {
    throw UsageError("option --" + name + ": '" + v + "' is not a finite number");
  }
  return d;
}

std::uint64_t Args::integer(const std::string& name) const {
  const std::string v = str(name);
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
  // Decimal digits only: strtoull alone skips leading blanks and wraps "-1" around to 2^64 - 1.
  const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || end != v.c_str() + v.size() || errno != 0) {
    throw UsageError("option --" + name + ": '" + v + "' is not a non-negative integer");
  }
  return n;
}

std::uint64_t Args::integer(const std::string& name, std::uint64_t min, std::uint64_t max) const {
  const std::uint64_t n = integer(name);
  if (n < min || n > max) {
    throw UsageError("option --" + name + ": must lie in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got " + std::to_string(n));
  }
  return n;
}

std::string Args::help() const {
  std::ostringstream os;
  for (const auto& n : order_) {
    const Spec& s = specs_.at(n);
    std::string left = "  --" + n + (s.is_flag ? "" : " " + s.value_name);
    if (left.size() < 26) left.resize(26, ' ');
    os << left << " " << s.help;
    if (s.default_value) os << " (default " << *s.default_value << ")";
    os << "\n";
  }
  return os.str();
}

}  // namespace mrmha::cli
