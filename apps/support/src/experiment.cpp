#include "mrmha/cli/experiment.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mrmha::cli {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", s);
  }
  return buf;
}

Progress::Progress(std::string program, std::size_t total)
    : program_(std::move(program)),
      total_(total),
      tty_(isatty(STDERR_FILENO) != 0),
      t0_(std::chrono::steady_clock::now()) {}

void Progress::step(const std::string& status) {
  ++done_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  const std::size_t total = std::max<std::size_t>(total_, 1);
  if (tty_) {
    constexpr std::size_t kWidth = 24;
    const std::size_t filled = done_ * kWidth / total;
    std::fprintf(stderr, "\r\033[K[%s%s] %zu/%zu %s elapsed, ETA %s | %s", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), done_, total_, duration_text(elapsed).c_str(),
                 duration_text(eta).c_str(), status.c_str());
    if (done_ == total_) std::fprintf(stderr, "\n");
  } else {
    const std::size_t tenth = done_ * 10 / total;
    if (tenth <= reported_ && done_ != total_) return;
    reported_ = tenth;
    std::fprintf(stderr, "%s: %3zu%% %zu/%zu plans, %s elapsed, ETA %s; %s\n", program_.c_str(), done_ * 100 / total,
                 done_, total_, duration_text(elapsed).c_str(), duration_text(eta).c_str(), status.c_str());
  }
  std::fflush(stderr);
}

void Table::text_line(std::ostream& os, const std::vector<std::string>& cells) const {
  std::string line;
  bool first = true;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const Column& c = columns_[i];
    if (!in_text(c)) continue;
    if (!first) line.append(static_cast<std::size_t>(c.gap), ' ');
    first = false;
    const std::string& s = i < cells.size() ? cells[i] : std::string();
    const auto width = static_cast<std::size_t>(c.width);
    const std::size_t pad = s.size() < width ? width - s.size() : 0;
    if (!c.left) line.append(pad, ' ');
    line += s;
    if (c.left) line.append(pad, ' ');
  }
  os << line << "\n";
}

void Table::write_text(std::ostream& os) const {
  std::vector<std::string> headers;
  for (const Column& c : columns_) headers.push_back(c.header);
  text_line(os, headers);
  for (const auto& row : rows_) text_line(os, row);
}

void Table::write_markdown(std::ostream& os) const {
  std::string head = "|";
  std::string rule = "|";
  for (const Column& c : columns_) {
    if (c.markdown.empty()) continue;
    head += " " + c.markdown + " |";
    rule += c.left ? "---|" : "---:|";
  }
  os << head << "\n" << rule << "\n";
  for (const auto& row : rows_) {
    std::string line = "|";
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (!columns_[i].markdown.empty()) line += " " + (i < row.size() ? row[i] : std::string()) + " |";
    os << line << "\n";
  }
}

CsvFile::CsvFile(const std::string& path, const std::string& header) : out_(path) { out_.stream() << header << "\n"; }

void CsvFile::separator() {
  if (!first_) out_.stream() << ',';
  first_ = false;
}

CsvFile& CsvFile::text(const std::string& s) {
  separator();
  if (s.find_first_of(",\"\n\r") == std::string::npos) {
    out_.stream() << s;
    return *this;
  }
  out_.stream() << '"';
  for (const char ch : s) {
    if (ch == '"') out_.stream() << '"';
    out_.stream() << ch;
  }
  out_.stream() << '"';
  return *this;
}

CsvFile& CsvFile::number(double v) {
  separator();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);  // NaN prints as nan
  out_.stream() << buf;
  return *this;
}

CsvFile& CsvFile::general(double v) {
  separator();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  out_.stream() << buf;
  return *this;
}

CsvFile& CsvFile::integer(std::uint64_t n) {
  separator();
  out_.stream() << n;
  return *this;
}

void CsvFile::end_row() {
  out_.stream() << "\n";
  first_ = true;
}

}  // namespace mrmha::cli
