#pragma once
// An output file that is written whole or not at all. Opening it creates an empty temporary
// file beside the target (so a path that cannot be written is refused before any work is
// done); write() fills the temporary file, then commit() renames it onto the target. A
// temporary file that is never committed is removed by the destructor, so a run that fails
// leaves no output behind.
#include <string>

namespace arborist {

class OutputFile {
 public:
  OutputFile() = default;
  // Throws InputError naming `flag` and `path` when the path is a directory or its folder
  // cannot take a new file.
  OutputFile(const std::string& flag, const std::string& path);
  ~OutputFile();
  OutputFile(OutputFile&& o) noexcept;
  OutputFile& operator=(OutputFile&& o) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool active() const { return !temp_.empty(); }
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  // Writes `text` to the temporary file (replacing what it held); throws InputError naming the
  // target if that fails.
  void write(const std::string& text);
  // Renames the temporary file onto the target; throws InputError if that fails.
  void commit();

 private:
  void discard() noexcept;

  std::string flag_, path_, temp_;
};

}  // namespace arborist
