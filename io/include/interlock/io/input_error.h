// Errors in user input (files, options). The message is one complete line:
// "FILE: PLACE: PROBLEM", PLACE a JSON pointer such as /contacts/3/normal/1.
// The CLI prints it and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace interlock {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace interlock
