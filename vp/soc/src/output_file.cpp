#include "arborist/vp/soc/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace fs = std::filesystem;

OutputFile::OutputFile(const std::string& path, const std::string& flag, const std::string& suffix)
    : path_(path), flag_(flag) {
  const std::string named = flag + " " + path;
  if (path.empty()) throw InputError(flag, "needs a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(named, "is a folder, not a file");
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(named, "the folder " + dir.string() + " does not exist");
  temp_ = (dir / ("." + p.filename().string() + "." + std::to_string(::getpid()) + ".tmp" + suffix)).string();
  // Creating the temporary file proves the folder takes a new file.
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    temp_.clear();
    throw InputError(named, std::string("cannot write there: ") + std::strerror(err));
  }
  ::close(fd);
}

OutputFile::OutputFile(OutputFile&& o) noexcept { *this = std::move(o); }

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    discard();
    path_ = std::move(o.path_);
    flag_ = std::move(o.flag_);
    temp_ = std::move(o.temp_);
    committed_ = o.committed_;
    o.path_.clear();
    o.temp_.clear();
  }
  return *this;
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::commit() {
  if (temp_.empty() || committed_) return;
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw InputError(flag_ + " " + path_, std::string("cannot write the file: ") + std::strerror(err));
  }
  committed_ = true;
}

void OutputFile::discard() {
  if (!temp_.empty() && !committed_) ::unlink(temp_.c_str());
  temp_.clear();
}

}  // namespace arborist::vp
