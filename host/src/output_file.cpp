#include "arborist/host/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "arborist/workloads/error.hpp"

namespace arborist {

OutputFile::OutputFile(const std::string& flag, const std::string& path) : flag_(flag), path_(path) {
  const std::string what = flag + " " + path;
  if (path.empty()) throw InputError(flag, "needs a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(what, "is a directory");
  std::vector<char> name(path.begin(), path.end());
  const char suffix[] = ".tmp-XXXXXX";
  name.insert(name.end(), suffix, suffix + sizeof suffix);  // with the terminating 0
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(what, std::string("cannot write a file there: ") + std::strerror(errno));
  temp_ = name.data();
  // mkstemp creates the file 0600; an output gets the usual permissions (0666 less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool ok = ::fchmod(fd, 0666 & ~mask) == 0;
  ::close(fd);
  if (!ok) {
    const int err = errno;
    discard();
    throw InputError(what, std::string("cannot set the file's permissions: ") + std::strerror(err));
  }
}

OutputFile::~OutputFile() { discard(); }

OutputFile::OutputFile(OutputFile&& o) noexcept
    : flag_(std::move(o.flag_)), path_(std::move(o.path_)), temp_(std::exchange(o.temp_, std::string())) {}

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    discard();
    flag_ = std::move(o.flag_);
    path_ = std::move(o.path_);
    temp_ = std::exchange(o.temp_, std::string());
  }
  return *this;
}

void OutputFile::write(const std::string& text) {
  std::FILE* f = std::fopen(temp_.c_str(), "w");
  if (!f) throw InputError(flag_ + " " + path_, std::string("cannot write: ") + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !ok)
    throw InputError(flag_ + " " + path_, std::string("write failed: ") + std::strerror(err));
}

void OutputFile::commit() {
  if (temp_.empty()) return;
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw InputError(flag_ + " " + path_, std::string("cannot write: ") + std::strerror(err));
  }
  temp_.clear();
}

void OutputFile::discard() noexcept {
  if (!temp_.empty()) std::remove(temp_.c_str());
  temp_.clear();
}

}  // namespace arborist
