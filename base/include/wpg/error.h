#pragma once
// wpg::base: the errors the project throws on purpose, one type per kind of failure, shared by every
// layer (planner, controllers, config, sim, the command line). Every message names what failed (the
// file, field or option, the precondition) and the problem. The command line maps each kind to its
// exit code (tools/cli/cli.h): input 2, internal 3, I/O 4, simulation 5.

#include <stdexcept>
#include <string>

namespace wpg {

/// Base class of every error the project throws on purpose; only its kinds below are thrown.
class Error : public std::runtime_error {
 protected:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// What the user gave is wrong: a file's content, a field, an option, a model without a name the
/// project needs. Nothing was written.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
};

/// A caller broke a documented precondition (too few knots, NaN input, zero alpha, ...). The
/// planner's inputs come from the user's files, so this is an input error.
class InvalidArgumentError : public InputError {
 public:
  explicit InvalidArgumentError(const std::string& what) : InputError(what) {}
};

/// The legs cannot reach the footholds: no torso height fits both legs (Stage 3.2). A plan the
/// user gave is refused with it; the online WPG refuses a foothold found off the plan with it.
class UnreachableError : public InvalidArgumentError {
 public:
  explicit UnreachableError(const std::string& what) : InvalidArgumentError(what) {}
};

/// A linear system that the method needs to solve is singular (to working precision): the input
/// admits no plan.
class SingularSystemError : public InputError {
 public:
  explicit SingularSystemError(const std::string& what) : InputError(what) {}
};

/// Reading or writing failed on the system's side: a full disk, a directory that went away, an
/// encoder (ffmpeg) that died, no off-screen GL context.
class IoError : public Error {
 public:
  explicit IoError(const std::string& what) : Error(what) {}
};

/// The simulation cannot go on: the physics diverged, or the world and the controller disagree.
class SimulationError : public Error {
 public:
  explicit SimulationError(const std::string& what) : Error(what) {}
};

/// A state the code should never reach (a bug): an invariant broke.
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& what) : Error(what) {}
};

}  // namespace wpg
