#pragma once
// The project's exceptions. Input problems carry where they were found so a user can fix them.
#include <stdexcept>
#include <string>

namespace rw {

// Any failure rotorwake reports to the user (exit status non-zero, message printed).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: a case file, an airfoil table, a grid. The message already names file, line/column,
// key and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

// A run that became non-physical (NaN, unbounded growth): stopped rather than writing garbage.
class DivergenceError : public Error {
 public:
  using Error::Error;
};

}  // namespace rw
