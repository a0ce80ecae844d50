#pragma once
// A file the front end writes (the JSON result, the UART output, the VCD trace). It is checked
// when it is named, before any work: its folder must exist and take a new file, and the path must
// not be a folder. It is written to a temporary file beside it and renamed into place by
// commit(), so a run that is refused, or fails before its output is complete, leaves nothing
// behind (the destructor removes an uncommitted temporary file).
#include <string>

namespace arborist::vp {

class OutputFile {
 public:
  OutputFile() = default;
  // `flag` names the output in errors ("--json", "platform.uart.output"); `suffix` ends the
  // temporary file's name (".vcd" for SystemC's trace writer, which appends it). Throws
  // InputError naming the flag and the path when the file cannot be written.
  OutputFile(const std::string& path, const std::string& flag, const std::string& suffix = "");
  OutputFile(OutputFile&& o) noexcept;
  OutputFile& operator=(OutputFile&& o) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool empty() const { return path_.empty(); }
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }  // where the writer writes
  // Renames the temporary file to the path (InputError naming the path when that fails).
  void commit();
  void discard();  // removes the temporary file

 private:
  std::string path_, flag_, temp_;
  bool committed_ = false;
};

}  // namespace arborist::vp
