#pragma once
// A minimal streaming JSON writer (objects, arrays, strings, numbers, bools)
// with correct string escaping (invalid UTF-8 as U+FFFD) and non-finite numbers
// written as null, and OutputStream, the checked all-or-nothing output of a report.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "mrmha/world/input_text.h"
#include "mrmha/world/output_file.h"

namespace mrmha::cli {

/// A file named on the command line, or standard output when there is none:
/// what is streamed is collected and written by commit(), a file all or nothing
/// (world::write_output_file(): a temporary file renamed into place), standard
/// output flushed and checked. A failure throws std::runtime_error with the
/// reason ("PATH: cannot write: No space left on device"). Nothing is written
/// when an exception leaves the scope before commit(), so a failed run leaves
/// no half-written report behind. Not copyable.
class OutputStream {
 public:
  explicit OutputStream(const std::optional<std::string>& path) : path_(path) {}
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;
  /// A writer that forgot commit() still writes, and its failure is still an
  /// exception, unless the scope is left by an exception (then nothing is written).
  ~OutputStream() noexcept(false) {
    if (!committed_ && std::uncaught_exceptions() == exceptions_) commit();
  }
  [[nodiscard]] std::ostream& stream() { return buffer_; }

  void commit() {
    committed_ = true;
    const std::string text = std::move(buffer_).str();
    if (path_) {
      world::write_output_file(*path_, text);
      return;
    }
    std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
    std::cout.flush();
    if (!std::cout || std::ferror(stdout) != 0) {
      const int err = errno;
      std::cout.clear();
      throw std::runtime_error("standard output: cannot write" +
                               (err != 0 ? ": " + std::generic_category().message(err) : std::string()));
    }
  }

 private:
  std::optional<std::string> path_;
  std::ostringstream buffer_;
  int exceptions_ = std::uncaught_exceptions();
  bool committed_ = false;
};

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& os) : os_(os) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(std::string_view k) {
    comma();
    string_literal(k);
    os_ << ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(std::string_view s) {
    comma();
    string_literal(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double d) {
    comma();
    if (std::isfinite(d)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", d);
      os_ << buf;
    } else {
      os_ << "null";
    }
    return *this;
  }
  JsonWriter& value(std::uint64_t n) {
    comma();
    os_ << n;
    return *this;
  }
  JsonWriter& value(std::int64_t n) {
    comma();
    os_ << n;
    return *this;
  }
  JsonWriter& value(unsigned n) { return value(static_cast<std::uint64_t>(n)); }
  JsonWriter& value(int n) { return value(static_cast<std::int64_t>(n)); }
  JsonWriter& value(bool b) {
    comma();
    os_ << (b ? "true" : "false");
    return *this;
  }
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

 private:
  JsonWriter& open(char c) {
    comma();
    os_ << c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    os_ << c;
    first_.pop_back();
    return *this;
  }
  void comma() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) os_ << ',';
      first_.back() = false;
    }
  }
  /// Invalid UTF-8 as U+FFFD (JSON text must be UTF-8), control characters escaped.
  void string_literal(std::string_view text) {
    const std::string s = world::valid_utf8(text);
    os_ << '"';
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      switch (ch) {
        case '"': os_ << "\\\""; break;
        case '\\': os_ << "\\\\"; break;
        case '\n': os_ << "\\n"; break;
        case '\r': os_ << "\\r"; break;
        case '\t': os_ << "\\t"; break;
        default:
          if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            os_ << buf;
          } else {
            os_ << ch;
          }
      }
    }
    os_ << '"';
  }

  std::ostream& os_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace mrmha::cli
