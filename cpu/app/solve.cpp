#include "solve.hpp"

namespace rw::app {

// The aerodynamic, structural and acoustic modules plug in here as they are built; a case whose
// physics is not part of this build is validated and resolved, and says so instead of inventing
// results.
std::string solve(const LoadedCase&, Backend, RunDirectory& dir) {
  dir.summary()["note"] = "case validated and resolved; this build has no time-marching solver yet";
  dir.log("case validated; no solver module in this build");
  return "validated";
}

}  // namespace rw::app
