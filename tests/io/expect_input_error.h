#pragma once
// Checks on the Errors the readers throw: that a call fails as bad input, and where.
#include <gtest/gtest.h>

#include <string>

#include "lidar_slam/common/error.h"

namespace lidar_slam::testing {

/// Runs f, which must throw an input Error; returns it for checks on message and location.
template <class F>
Error input_error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
    return e;
  }
  ADD_FAILURE() << "no Error thrown";
  return Error(ErrorKind::kInternal, "none");
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace lidar_slam::testing
