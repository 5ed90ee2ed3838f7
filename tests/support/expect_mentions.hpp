// Checks that an error message names what it must (file, key, range, line, column...).
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace gc::test {

inline void expectMentions(const std::string& message, std::initializer_list<const char*> parts) {
  ASSERT_FALSE(message.empty()) << "the input was accepted";
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << message << "\n lacks: " << p;
}

}  // namespace gc::test
