#include "interlock/io/input_error.h"

#include <utility>

namespace interlock {

InputError::InputError(std::string file, std::string place, std::string problem)
    : InputError(file + ": " + (place.empty() ? "" : place + ": ") + problem, file, place, problem) {}

InputError::InputError(std::string file, std::string place, std::string problem, Vector point)
    : InputError(std::move(file), std::move(place), std::move(problem)) {
  point_ = std::move(point);
}

InputError InputError::at_line(std::string file, std::size_t line, std::string problem) {
  const std::string number = std::to_string(line);
  return InputError(file + ":" + number + ": " + problem, file, "line " + number, problem);
}

// The other constructors build `message` from copies of the parts, so that
// the parts are moved only here (argument evaluation order is unspecified).
InputError::InputError(const std::string& message, std::string file, std::string place, std::string problem)
    : std::runtime_error(message), file_(std::move(file)), place_(std::move(place)), problem_(std::move(problem)) {}

}  // namespace interlock
