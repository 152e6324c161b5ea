// Command-line flags with the validation rules of SPEC section 7: every flag has a default, an
// invalid value stops the program before any work with one line naming the flag and the accepted
// range, and a non-zero exit; a flag given twice is refused. Built on CLI11; every flag but the
// output path is also recorded as an output attribute.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "attribute.hpp"

namespace CLI { class App; }

namespace granular {

// An interval lo (<|<=) v (<|<=) hi for a numeric flag.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  std::string describe(const std::string& name) const;  // e.g. "0 < eps <= 1"
};

Range any();
Range positive();      // v > 0
Range non_negative();  // v >= 0
Range restitution();   // 0 < ε <= 1
Range packing();       // 0 < η < 0.9069 (hexagonal close packing)

// The output grid t_k = k dt_out (SPEC sections 3 and 7) must end at t_end, or a run would stop at
// the last t_k before it: an error line naming --dt-out when t_end is not a whole number of
// intervals (to 1e-9), else "". For Cli::rule.
std::string whole_output_intervals(double t_end, double dt_out);
// The number of those intervals (once whole_output_intervals has passed): the engines' output count.
long output_intervals(double t_end, double dt_out);

class Cli {
 public:
  Cli(std::string program, std::string description);
  ~Cli();
  Cli(const Cli&) = delete;
  Cli& operator=(const Cli&) = delete;

  Cli& real(const std::string& flag, double& value, const std::string& help, Range range = any());
  Cli& integer(const std::string& flag, long& value, const std::string& help, Range range = any());
  // Comma-separated reals; count 0 means any length.
  Cli& reals(const std::string& flag, std::vector<double>& value, const std::string& help,
             Range range = any(), std::size_t count = 0);
  // Comma-separated times >= 0, each at most once (snapshot times: a repeated one is a typo).
  Cli& times(const std::string& flag, std::vector<double>& value, const std::string& help);
  // A word; with choices, only those are accepted.
  Cli& word(const std::string& flag, std::string& value, const std::string& help,
            std::vector<std::string> choices = {});
  // An output path; must be writable (checked at parse time by creating nothing).
  Cli& output(const std::string& flag, std::string& value, const std::string& help);
  // A check across flags, run after parsing: returns an error line or "".
  Cli& rule(std::function<std::string()> check);

  // Parses argv; on --help prints usage and exits 0, on any error (a flag given twice included) prints one line to stderr
  // ("<program>: error: ...") and exits 2.
  void parse(int argc, char** argv);

  // Every flag but output() ones by its name with '-' as '_' (so --t-therm is "t_therm"), with its final value.
  Attributes parameters() const;
  const std::string& program() const { return program_; }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string program_;
  CLI::App* app_;
  std::vector<std::function<void(Attributes&)>> recorders_;
  std::vector<std::function<std::string()>> rules_;
  std::vector<std::string> list_flags_;  // comma-separated flags (CLI11 drops their empty items)
};

}  // namespace granular
