// Errors in user input (files, options): which file, where in it, and what
// is wrong. what() is the one line the CLI prints (then it exits with
// status 2): "FILE: PLACE: PROBLEM" (PLACE a JSON pointer such as
// /contacts/3/normal/1, or "byte 162"), "FILE:LINE: PROBLEM" for a line of a
// text format, or "FILE: PROBLEM" when no place applies. A problem at a
// point (an overlap, a face crossing itself) also carries the point exactly;
// the sentence prints it in decimals.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

class InputError : public std::runtime_error {
 public:
  // `place` may be empty.
  InputError(std::string file, std::string place, std::string problem);
  InputError(std::string file, std::string place, std::string problem, Vector point);
  // Line `line` (from 1) of a text file; place() is "line LINE".
  static InputError at_line(std::string file, std::size_t line, std::string problem);

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& problem() const { return problem_; }
  // Empty unless the problem is at a point.
  const Vector& point() const { return point_; }

 private:
  InputError(const std::string& message, std::string file, std::string place, std::string problem);

  std::string file_;
  std::string place_;
  std::string problem_;
  Vector point_;
};

}  // namespace interlock
