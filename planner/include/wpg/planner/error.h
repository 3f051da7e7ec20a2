#pragma once
// Exceptions thrown by the planner. Every message names the violated precondition.

#include <stdexcept>
#include <string>

namespace wpg {

/// Base class of every error the project throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A caller broke a documented precondition (too few knots, NaN input, zero alpha, ...).
class InvalidArgumentError : public Error {
 public:
  explicit InvalidArgumentError(const std::string& what) : Error(what) {}
};

/// A linear system that the method needs to solve is singular (to working precision).
class SingularSystemError : public Error {
 public:
  explicit SingularSystemError(const std::string& what) : Error(what) {}
};

}  // namespace wpg
