// Command-line parsing on top of CLI11 (see cli.hpp).
#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "h5file.hpp"

namespace granular {

namespace {
// Edit distance of two flags (insertions, deletions, substitutions), for a misspelt flag's hint.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The program's flag nearest to an unknown one ("--etaa" -> "--eta"), if within two edits.
std::string nearest_flag(const CLI::App& app, const std::string& unknown) {
  std::string best;
  std::size_t best_distance = 3;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& name : o->get_lnames()) {
      const std::size_t dist = edit_distance(unknown, "--" + name);
      if (dist < best_distance) best_distance = dist, best = "--" + name;
    }
  }
  return best;
}

// "" if text is a number within range, else why not (what follows "<flag>: " in the message).
std::string check_real(const std::string& text, const Range& range, const std::string& name) {
  const std::string expected = " (expected " + range.describe(name) + ")";
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size()) return "'" + text + "' is not a number" + expected;
  } catch (const std::invalid_argument&) {
    return "'" + text + "' is not a number" + expected;
  } catch (const std::out_of_range&) {  // beyond a double's range, or below its normal numbers (1e-310)
    return "value " + text + " is out of range" + expected;
  }
  if (!range.contains(v)) return "value " + text + " is out of range" + expected;
  return "";
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string attr_name(const std::string& flag) {
  std::string n = flag.substr(flag.find_first_not_of('-'));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}
}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe(const std::string& name) const {
  std::string s;
  if (std::isfinite(lo)) s += format_number(lo) + (lo_open ? " < " : " <= ");
  s += name;
  if (std::isfinite(hi)) s += (hi_open ? " < " : " <= ") + format_number(hi);
  if (!std::isfinite(lo) && !std::isfinite(hi)) s += " finite";
  return s;
}

Range any() { return {}; }
Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
Range restitution() { return {0.0, 1.0, true, false}; }
Range packing() { return {0.0, 0.9069, true, true}; }

long output_intervals(double t_end, double dt_out) { return std::lround(t_end / dt_out); }

std::string whole_output_intervals(double t_end, double dt_out) {
  const double k = t_end / dt_out;
  if (t_end > 0 && k < 1.0 - 1e-9) {  // (not even one interval)
    char msg[160];
    std::snprintf(msg, sizeof msg, "--dt-out: %g is longer than --t-end = %g (no output interval)", dt_out, t_end);
    return msg;
  }
  if (std::fabs(k - std::round(k)) <= 1e-9 * std::max(1.0, k)) return "";
  char msg[256];
  std::snprintf(msg, sizeof msg,
                "--dt-out: t-end = %g is not a whole number of output intervals (t-end / dt-out = %.6g); the run "
                "would stop at t = %g",
                t_end, k, std::floor(k) * dt_out);
  return msg;
}

Cli::Cli(std::string program, std::string description)
    : program_(std::move(program)), app_(new CLI::App(std::move(description), program_)) {
  app_->option_defaults()->always_capture_default();
  app_->get_formatter()->column_width(34);
}

Cli::~Cli() { delete app_; }

void Cli::fail(const std::string& message) const {
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::cerr << program_ << ": error: " << line << '\n';
  std::exit(2);
}

Cli& Cli::real(const std::string& flag, double& value, const std::string& help, Range range) {
  const std::string name = attr_name(flag);
  auto check = [range, name](const std::string& text) { return check_real(text, range, name); };
  app_->add_option(flag, value, help + " [" + range.describe(name) + "]")->check(CLI::Validator(check, "REAL"));
  recorders_.push_back([name, &value](Attributes& a) { a.emplace_back(name, value); });
  return *this;
}

Cli& Cli::integer(const std::string& flag, long& value, const std::string& help, Range range) {
  const std::string name = attr_name(flag);
  auto check = [range, name](const std::string& text) -> std::string {
    long v = 0;
    try {
      std::size_t used = 0;
      v = std::stol(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      return "'" + text + "' is not an integer (expected " + range.describe(name) + ")";
    }
    if (!range.contains(static_cast<double>(v)))
      return "value " + text + " is out of range (expected " + range.describe(name) + ")";
    return "";
  };
  app_->add_option(flag, value, help + " [" + range.describe(name) + "]")->check(CLI::Validator(check, "INT"));
  recorders_.push_back([name, &value](Attributes& a) { a.emplace_back(name, static_cast<std::int64_t>(value)); });
  return *this;
}

Cli& Cli::reals(const std::string& flag, std::vector<double>& value, const std::string& help, Range range,
                std::size_t count) {
  const std::string name = attr_name(flag);
  auto* opt = app_->add_option(flag, value, help + " [comma-separated, each " + range.describe(name) + "]");
  opt->delimiter(',');
  list_flags_.push_back(flag);
  opt->check(CLI::Validator(
      [range, name](const std::string& text) { return check_real(text, range, name); }, "REAL,..."));
  if (count > 0) {
    rules_.push_back([&value, count, flag]() -> std::string {
      if (value.size() != count)
        return flag + ": expected " + std::to_string(count) + " comma-separated values, got " +
               std::to_string(value.size());
      return "";
    });
  }
  recorders_.push_back([name, &value](Attributes& a) { a.emplace_back(name, value); });
  return *this;
}

Cli& Cli::word(const std::string& flag, std::string& value, const std::string& help,
               std::vector<std::string> choices) {
  const std::string name = attr_name(flag);
  auto* opt = app_->add_option(flag, value, help);
  if (!choices.empty()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    opt->description(help + " [one of: " + list + "]");
    opt->check(CLI::Validator(
        [choices, list](const std::string& text) -> std::string {
          if (std::find(choices.begin(), choices.end(), text) == choices.end())
            return "'" + text + "' is not one of: " + list;
          return "";
        },
        "WORD"));
  }
  recorders_.push_back([name, &value](Attributes& a) { a.emplace_back(name, value); });
  return *this;
}

Cli& Cli::output(const std::string& flag, std::string& value, const std::string& help) {
  // (not among parameters(): where a file is written is not what it holds, and the same run written
  // elsewhere gives the same bytes)
  app_->add_option(flag, value, help);
  rules_.push_back([&value, flag]() -> std::string {
    namespace fs = std::filesystem;
    if (value.empty()) return flag + ": empty path";
    fs::path dir = fs::path(value).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return flag + ": directory '" + dir.string() + "' does not exist";
    if (fs::is_directory(fs::path(value), ec)) return flag + ": '" + value + "' is a directory";
    // The finished file is renamed over the path: that would replace a link, device or FIFO there
    // (as root, even /dev/null) instead of writing to it.
    const fs::file_status existing = fs::symlink_status(fs::path(value), ec);
    if (fs::exists(existing) && !fs::is_regular_file(existing))
      return flag + ": '" + value + "' exists and is not a regular file (" +
             (fs::is_symlink(existing) ? "a symbolic link: give the path it points to" : "a device, FIFO or socket") + ")";
    // The writer's temporary file created and removed, by its own name (access(W_OK) says yes to
    // root even on a read-only or pseudo file system, and a name too long shows only here).
    const std::string probe = H5File::temporary_path(value);
    // (not O_EXCL: a regular file of that name is a temporary left by a killed run whose pid was
    // ours, which the writer truncates anyway; anything else there is neither followed nor opened)
    const fs::file_status stale = fs::symlink_status(fs::path(probe), ec);
    if (fs::exists(stale) && !fs::is_regular_file(stale))
      return flag + ": '" + probe + "', the writer's temporary file, exists and is not a regular file";
    const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_NONBLOCK, 0600);
    if (fd < 0) {
      const int err = errno;
      if (err == ENAMETOOLONG) return flag + ": file name too long (the writer adds '.tmp-<pid>' to it)";
      return flag + ": cannot create files in directory '" + dir.string() + "' (" + std::strerror(err) + ")";
    }
    close(fd);
    unlink(probe.c_str());
    return "";
  });
  return *this;
}

Cli& Cli::rule(std::function<std::string()> check) {
  rules_.push_back(std::move(check));
  return *this;
}

Cli& Cli::times(const std::string& flag, std::vector<double>& value, const std::string& help) {
  reals(flag, value, help, non_negative());
  rules_.push_back([&value, flag]() -> std::string {
    std::vector<double> sorted = value;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice == sorted.end()) return "";
    char msg[128];
    std::snprintf(msg, sizeof msg, "%s: the time %g is given twice", flag.c_str(), *twice);
    return msg;
  });
  return *this;
}

void Cli::parse(int argc, char** argv) {
  // Every flag at most once, lists included: a second value replacing (or extending) the first one
  // hides a mistake in the command that made the line.
  std::vector<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) continue;
    const std::string flag = arg.substr(0, arg.find('='));
    if (app_->get_option_no_throw(flag) == nullptr) continue;  // (unknown: CLI11's message below)
    if (std::find(given.begin(), given.end(), flag) != given.end()) fail(flag + ": given more than once");
    given.push_back(flag);
  }
  // An empty item ("1,,2", "1,") is a typo CLI11 would silently drop.
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    for (const auto& flag : list_flags_) {
      std::string list;
      if (arg == flag && i + 1 < argc) list = argv[i + 1];
      else if (arg.rfind(flag + "=", 0) == 0) list = arg.substr(flag.size() + 1);
      else continue;
      if (list.empty() || list.front() == ',' || list.back() == ',' || list.find(",,") != std::string::npos)
        fail(flag + ": an empty item in '" + list + "'");
    }
  }
  try {
    app_->parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_->help();
    std::exit(0);
  } catch (const CLI::ExtrasError&) {
    // (CLI11's own message lists them last first)
    std::string extras, hint;
    for (const auto& a : app_->remaining()) {
      extras += (extras.empty() ? "" : " ") + a;
      if (hint.empty() && a.rfind("--", 0) == 0) hint = nearest_flag(*app_, a);
    }
    fail("unexpected arguments: " + extras + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
  } catch (const CLI::ParseError& e) {
    fail(e.what());
  }
  for (const auto& r : rules_) {
    const std::string msg = r();
    if (!msg.empty()) fail(msg);
  }
}

Attributes Cli::parameters() const {
  Attributes a;
  for (const auto& r : recorders_) r(a);
  return a;
}

}  // namespace granular
