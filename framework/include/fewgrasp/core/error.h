#pragma once
/// @file Exception types: misuse and bad input throw; expected outcomes are statuses.
#include <stdexcept>
#include <string>

namespace fewgrasp {

/// Base of every exception fewgrasp throws; what() is one line meant for a person.
class Exception : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input: a file, an option or a value that does not meet its constraint.
class InputError : public Exception {
 public:
  using Exception::Exception;
};

/// An API called against its contract (wrong sizes, wrong order of calls).
class UsageError : public Exception {
 public:
  using Exception::Exception;
};

}  // namespace fewgrasp
