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

}  // namespace gc

#define GC_PARSE(app, argc, argv)                         \
  (app).set_version_flag("--version", gc::versionText()); \
  try {                                                   \
    (app).parse((argc), (argv));                          \
  } catch (const CLI::ParseError& parse_error) {          \
    const int parse_code = (app).exit(parse_error);       \
    return parse_code == 0 ? 0 : gc::kExitUsage;          \
  }                                                       \
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
