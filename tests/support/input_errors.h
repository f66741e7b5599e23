// Checking InputError messages in the reader tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "interlock/io/input_error.h"

namespace interlock::testing {

// Runs `read` and returns the InputError message ("" and a failure if none);
// the message must be one line.
template <typename Read>
std::string error_of(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace interlock::testing
