#pragma once
// Build facts a run records in its directory (run.json) and `biofsi --version` prints.

namespace biofsi::app {

// The short git revision of the source the program was built from, "-dirty" when it had
// uncommitted changes, "unknown" outside a git checkout. Generated at every build
// (solver/cmake/GitRevision.cmake).
const char* git_revision();

}  // namespace biofsi::app
