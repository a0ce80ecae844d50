#pragma once
// Opening the loaders' input files (private to the library).
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "arborist/workloads/error.hpp"

namespace arborist {
namespace input {

// Opens `path` for reading; a directory, a missing or an unreadable file is an InputError
// naming the path ("cannot open " + what when it cannot be opened).
inline std::ifstream open(const std::string& path, const std::string& what,
                          std::ios::openmode mode = std::ios::in) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not " + what);
  std::ifstream in(path, mode);
  if (!in) throw InputError(path, "cannot open " + what);
  return in;
}

}  // namespace input
}  // namespace arborist
