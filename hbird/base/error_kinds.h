// The two kinds of failure a command reports (base/exit_code.h): the
// user's input is wrong (a file, a key, a value, a directory: exit 1), or
// running it failed (a write, a plot tool, a renderer, a plugin, MuJoCo:
// exit 2). Every hbird exception derives from one of them, so the command
// boundary decides the exit code by kind, not by a list of types; anything
// else that reaches it is a defect in hbird and exits 2.
#ifndef HBIRD_BASE_ERROR_KINDS_H_
#define HBIRD_BASE_ERROR_KINDS_H_

#include <stdexcept>

namespace hbird {

// what() is one line naming the file or key and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// what() is one line naming what failed (a path, a tool, a law).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hbird

#endif  // HBIRD_BASE_ERROR_KINDS_H_
