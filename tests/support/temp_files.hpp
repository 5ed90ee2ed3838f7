// Temporary files and folders for tests, in a folder of the test process's own (processTempRoot).
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <fstream>
#include <string>

namespace gc::test {

/// This test process's own folder under the system temp dir, made once by mkdtemp (a new name,
/// mode 0700, created atomically: no other process's folder or link is ever taken for it), and
/// removed when the process ends if every test passed (kept to look at otherwise). Two suites run
/// at once (two build folders, or ctest beside a hand-run gc_tests) never share a folder.
inline const std::filesystem::path& processTempRoot() {
  static const std::filesystem::path root = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "gc_tests_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    return std::filesystem::path(pattern);
  }();
  // Registered once root is made, so that the removal runs before root's own destructor.
  static const bool registered = [] {
    std::atexit([] {
      if (!::testing::UnitTest::GetInstance()->Passed()) return;
      std::error_code ec;
      std::filesystem::remove_all(root, ec);
    });
    return true;
  }();
  (void)registered;
  return root;
}

/// A fresh folder inside processTempRoot(), named after the running test.
inline std::string tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const auto dir = processTempRoot() / ("gc_test_" + name);
  std::filesystem::remove_all(dir);  // inside this process's own folder: only what this process wrote
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace gc::test
