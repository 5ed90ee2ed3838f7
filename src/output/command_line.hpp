// Parsing a command line with CLI11: --help exits 0, and every usage error exits 2, the code
// README.md documents for bad input (CLI11's own codes are 104-114). Standard output is then
// line-buffered, so that a run's lines reach a log file (or a scheduler's) as they are printed.
// Every executable answers --version with the version and the git revision it was built from.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>

#include "output/version.hpp"

namespace gc {

inline constexpr int kExitUsage = 2;

/// A task id or a seed written as decimal digits alone (at most 19, so that it fits a 64-bit
/// integer). CLI11 itself takes " 1", "0x1" and "1e3" for numbers and, into an unsigned, "-1" as
/// 2^64 - 1: an id or a seed other than the one typed.
inline const CLI::Validator kDecimalDigits(
    [](std::string& text) -> std::string {
      const bool digits = !text.empty() && text.size() <= 19 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "'" + text + "' is not a whole number written in decimal digits (0 ... 10^19 - 1)";
    },
    "DIGITS");

/// The exit codes every tool of the project uses (README.md, "What each executable does").
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 done; 1 a study with failed runs; 2 bad input (nothing was run); 3 a numerical "
    "instability (the message names the step and the grain); 4 stopped by SIGTERM or Ctrl-C (a collapse "
    "after writing its checkpoint: collapse --resume DIR goes on).";

}  // namespace gc

#define GC_PARSE(app, argc, argv)                         \
  (app).set_version_flag("--version", gc::versionText()); \
  (app).footer(gc::kExitCodesHelp);                       \
  try {                                                   \
    (app).parse((argc), (argv));                          \
  } catch (const CLI::ParseError& parse_error) {          \
    const int parse_code = (app).exit(parse_error);       \
    return parse_code == 0 ? 0 : gc::kExitUsage;          \
  }                                                       \
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
