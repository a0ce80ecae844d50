#pragma once
// Errors in user input (files, flags, parameters). The message names the input and the problem.
#include <stdexcept>
#include <string>

namespace arborist {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& input, const std::string& problem)
      : std::runtime_error(input + ": " + problem) {}
};

}  // namespace arborist
