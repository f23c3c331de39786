/// @file
/// Expect a call to throw InvalidArgument whose message names the offending value: the message is the
/// contract of a refused argument, so the tests check its text, not only the exception type.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "robossis/core/check.hpp"

namespace robossis::test {

template <class F>
void expect_invalid(F&& make, const std::string& fragment) {
  try {
    make();
    ADD_FAILURE() << "expected InvalidArgument containing '" << fragment << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace robossis::test
