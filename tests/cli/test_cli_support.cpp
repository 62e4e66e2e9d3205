// The pieces of the mrmha tool that hostile command lines and outputs meet (issue 15): the checked integer
// options, the start option's bounds, the JSON writer's escaping, the all-or-nothing OutputStream, the
// output checks before the work (check_outputs) and OutputBatch. The commands themselves are tested
// end to end by the cli.hostile_* tests (exit status and standard error, tests/cli/expect.cmake).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/cli/args.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/cli/starts.h"
#include "mrmha/footstep/planner.h"

namespace mrmha::cli {
namespace {

namespace fs = std::filesystem;

/// Args declaring `options` (each with a value) and the flags "json" and "help", parsed from `words`.
Args parsed(const std::vector<std::string>& options, std::vector<std::string> words) {
  Args a;
  for (const std::string& o : options) a.option(o, "V", "help");
  a.flag("json", "help");
  a.flag("help", "help");
  std::vector<char*> argv = {const_cast<char*>("prog")};
  for (std::string& w : words) argv.push_back(w.data());
  a.parse(static_cast<int>(argv.size()), argv.data(), 1);
  return a;
}

template <class F>
std::string usage_error(F f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a usage error: ") + e.what();
  }
  return "<no error>";
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no error>";
}

/// A directory of its own (test cases run in parallel processes).
class Dir {
 public:
  Dir() : path_(fs::temp_directory_path() / ("mrmha_test_cli_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Dir() { fs::remove_all(path_); }
  Dir(const Dir&) = delete;
  Dir& operator=(const Dir&) = delete;
  [[nodiscard]] std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliArgs, IntegersAreCheckedNeverNarrowed) {
  EXPECT_EQ(parsed({"n"}, {"--n", "18446744073709551615"}).integer("n"), 18446744073709551615ULL);
  EXPECT_EQ(usage_error([] {
              (void)parsed({"n"}, {"--n", "18446744073709551616"}).integer("n");
            }),
            "option --n: '18446744073709551616' is not a non-negative integer");
  for (const char* bad : {"-1", "+-1", "1e3", " 1", "0x10", ""}) {
    EXPECT_EQ(usage_error([&] {
                (void)parsed({"n"}, {"--n", bad}).integer("n");
              }),
              "option --n: '" + std::string(bad) + "' is not a non-negative integer")
        << bad;
  }
  EXPECT_EQ(parsed({"n"}, {"--n=7"}).integer("n", 1, 7), 7u);
  EXPECT_EQ(usage_error([] {
              (void)parsed({"n"}, {"--n", "4294967297"}).integer("n", 1, 256);
            }),
            "option --n: must lie in [1, 256], got 4294967297");
  EXPECT_EQ(usage_error([] {
              (void)parsed({"n"}, {"--n", "0"}).integer("n", 1, 256);
            }),
            "option --n: must lie in [1, 256], got 0");
}

TEST(CliStarts, AbsurdStartsAreRefused) {
  const Start s = parse_start("1.5,-2,3.1,0.2");
  EXPECT_EQ(s.x, 1.5);
  EXPECT_EQ(s.y, -2.0);
  EXPECT_EQ(s.yaw, 3.1);
  EXPECT_EQ(s.z, 0.2);
  EXPECT_EQ(usage_error([] { (void)parse_start("0,0,1e17"); }),
            "option --start: THETA 1e+17 is out of range (at most 2 pi = 6.28319 rad in magnitude)");
  EXPECT_EQ(usage_error([] { (void)parse_start("-1e300,0,0"); }),
            "option --start: X -1e+300 is out of range (at most 1000 m in magnitude)");
  EXPECT_EQ(usage_error([] { (void)parse_start("0,0,0,1001"); }),
            "option --start: Z 1001 is out of range (at most 1000 m in magnitude)");
  EXPECT_EQ(usage_error([] { (void)parse_start("0,0,inf"); }),
            "option --start: 'inf' in '0,0,inf' is not a finite number");
}

TEST(CliStarts, LongFieldBuildsShowTheirProgress) {
  const auto progress = field_progress_printer("goal 'far'", 60.0);
  ::testing::internal::CaptureStderr();
  progress("walk field", 4.04);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "goal 'far': building the walk field, 4.0 s so far (time limit 60 s)\n");
  EXPECT_TRUE(make_request<footstep::PlanRequest>("far", Start{}, PlannerConfig{}, Budget{1, 60.0}).field_progress);
}

TEST(CliJson, StringsAreValidJsonWhateverTheBytes) {
  std::ostringstream os;
  JsonWriter w(os);
  w.begin_object()
      .field("name", std::string("a\xff"
                                 "b\x1b\x7f\"\\\n\xc3\xa9"))
      .end_object();
  EXPECT_EQ(os.str(),
            "{\"name\":\"a\xEF\xBF\xBD"
            "b\\u001b\\u007f\\\"\\\\\\n\xc3\xa9\"}");
}

TEST(CliOutputs, AReportIsWrittenWholeOrNotAtAll) {
  const Dir dir;
  const std::string file = dir / "report.json";
  {
    OutputStream out(file);
    out.stream() << "{}\n";
    EXPECT_FALSE(fs::exists(file));  // nothing before commit()
    out.commit();
  }
  EXPECT_EQ(read_text(file), "{}\n");
  // An exception before commit(): the old report stays, nothing half-written.
  EXPECT_EQ(error_of([&] {
              OutputStream out(file);
              out.stream() << "{\"partial\":";
              throw std::runtime_error("planning failed");
            }),
            "planning failed");
  EXPECT_EQ(read_text(file), "{}\n");
  // A writer that forgets commit() still writes, and its failure is still an exception.
  { OutputStream(file).stream() << "[]"; }
  EXPECT_EQ(read_text(file), "[]");
  EXPECT_EQ(error_of([] { OutputStream(std::string("/dev/full")).stream() << "x"; }),
            "/dev/full: cannot write: No space left on device");
}

TEST(CliOutputs, CheckedBeforeTheWork) {
  const Dir dir;
  const std::string scene = dir / "scene.yaml";
  std::ofstream(scene) << "version: 1\n";
  fs::create_symlink(scene, dir / "link.yaml");
  const std::vector<std::string> options = {"scene", "svg"};
  EXPECT_EQ(error_of([&] {
              check_outputs(parsed(options, {"--scene", scene, "--svg", dir / "out.svg"}));
            }),
            "<no error>");
  EXPECT_EQ(error_of([&] {
              check_outputs(parsed(options, {"--scene", scene, "--svg", dir / "link.yaml"}));
            }),
            "option --svg: " + (dir / "link.yaml") + ": is the input file of --scene (" + scene +
                "); writing it would destroy the input");
  const std::string dotted = dir / "../" + fs::path(dir / "").parent_path().filename().string() + "/scene.yaml";
  EXPECT_TRUE(same_file(dotted, scene));
  EXPECT_TRUE(same_file(dir / "new.svg", dir / "./new.svg"));  // neither exists yet
  EXPECT_FALSE(same_file(dir / "a.svg", dir / "b.svg"));
  EXPECT_EQ(error_of([&] {
              check_outputs(parsed(options, {"--svg", dir / "x", "--json=" + dir / "./x"}));
            }),
            "option --json: " + (dir / "./x") + ": is also the file of --svg");
  EXPECT_EQ(error_of([&] {
              check_outputs(parsed(options, {"--svg", "/dev/null", "--json=/dev/null"}));
            }),
            "<no error>");  // a device may take several outputs
  EXPECT_EQ(usage_error([&] { check_outputs(parsed(options, {"--svg", ""})); }), "option --svg: an empty file name");
  EXPECT_EQ(error_of([&] { check_outputs(parsed(options, {"--json"})); }), "<no error>");  // standard output
}

TEST(CliOutputs, OneFailedOutputDoesNotPreventTheOthers) {
  OutputBatch batch;
  std::vector<int> written;
  batch.attempt([&] { throw std::runtime_error("a.svg: cannot write: No space left on device"); });
  batch.attempt([&] { written.push_back(2); });
  batch.attempt([&] { throw std::runtime_error("c.json: cannot write: File too large"); });
  EXPECT_EQ(written, std::vector<int>{2});
  EXPECT_EQ(error_of([&] { batch.finish(); }),
            "a.svg: cannot write: No space left on device\nc.json: cannot write: File too large");
  EXPECT_EQ(error_of([] { OutputBatch().finish(); }), "<no error>");
}

}  // namespace
}  // namespace mrmha::cli
