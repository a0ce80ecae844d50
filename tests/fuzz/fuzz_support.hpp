#pragma once
// Shared by the libFuzzer targets: the input as a file for loaders that take a path (a memfd,
// so no disk is touched), the invariant every loader keeps (a refusal is an InputError whose
// message names the input), and a reader that takes typed values from the input bytes.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "arborist/workloads/error.hpp"

namespace arborist::fuzz {

// Stops the run as a finding, with the reason on stderr (libFuzzer saves the input).
[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", why.c_str());
  std::abort();
}

}  // namespace arborist::fuzz

// Checks an invariant; the message (any expression giving a std::string) is built only when
// the check fails, so passing checks cost nothing.
#define FUZZ_CHECK(cond, why)                      \
  do {                                             \
    if (!(cond)) ::arborist::fuzz::fail(why);      \
  } while (0)

namespace arborist::fuzz {

// One memfd per process, rewritten for every input; path() opens it as a file.
class MemFile {
 public:
  MemFile() : fd_(memfd_create("fuzz-input", MFD_CLOEXEC)) {
    FUZZ_CHECK(fd_ >= 0, "memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  const std::string& write(const uint8_t* data, size_t size) {
    FUZZ_CHECK(ftruncate(fd_, 0) == 0, "ftruncate failed");
    size_t done = 0;
    while (done < size) {
      const ssize_t n = pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      FUZZ_CHECK(n > 0, "pwrite failed");
      done += static_cast<size_t>(n);
    }
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

inline MemFile& input_file() {
  static MemFile f;
  return f;
}

// A loader's refusal: the message starts with the input's name.
inline void check_refusal(const InputError& e, const std::string& input) {
  const std::string what = e.what();
  FUZZ_CHECK(what.rfind(input + ": ", 0) == 0 && what.size() > input.size() + 2,
        "the message does not name the input: '" + what + "'");
}

// Takes values from the input front to back; past the end everything reads 0.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  bool empty() const { return n_ == 0; }
  size_t left() const { return n_; }
  uint8_t u8() { return n_ ? (--n_, *p_++) : 0; }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint32_t u32() { return u16() | (static_cast<uint32_t>(u16()) << 16); }
  // The rest as a string.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_), n_);
    p_ += n_;
    n_ = 0;
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

}  // namespace arborist::fuzz
