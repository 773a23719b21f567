#pragma once
// The message of the triact::Error that `f` throws, or "" when it throws none.

#include <functional>
#include <string>

#include "core/util/error.h"

namespace triact::test {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// gtest: the call throws a triact::Error whose message contains every one of `parts`.
#define EXPECT_ERROR_WITH(call, ...)                                                     \
  do {                                                                                   \
    const std::string triact_msg_ = ::triact::test::errorOf([&] { call; });              \
    EXPECT_FALSE(triact_msg_.empty()) << "no triact::Error from " #call;                 \
    for (const std::string& triact_part_ : {__VA_ARGS__})                                \
      EXPECT_NE(triact_msg_.find(triact_part_), std::string::npos)                       \
          << "message '" << triact_msg_ << "' lacks '" << triact_part_ << "'";           \
  } while (0)

}  // namespace triact::test
