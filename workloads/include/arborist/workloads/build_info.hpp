#pragma once
// What this build is: the project's version and the git commit it was built from, captured at
// build time into one generated .cpp (cmake/write_build_info.cmake), so a new commit recompiles
// that file alone. Both tools print them with --version and record them in every result's
// provenance (docs/results.md).
namespace arborist::build_info {

const char* version();  // the project's version (CMake's PROJECT_VERSION), e.g. "0.1.0"
// The commit's full SHA-1, with "-dirty" when tracked files had uncommitted changes; "unknown"
// outside a git checkout (a source archive) or without git.
const char* commit();

}  // namespace arborist::build_info
