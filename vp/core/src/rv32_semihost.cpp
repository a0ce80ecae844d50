// RISC-V semihosting (the Arm semihosting calls behind slli x0,x0,0x1f; ebreak; srai x0,x0,7),
// as much of it as picolibc's --oslib=semihost needs for console output and exit codes.
// Memory is accessed untimed: the call costs the ebreak's `system` cycles.
#include <string>

#include "arborist/vp/core/rv32_core.h"

namespace arborist::vp {
namespace {

constexpr uint32_t kSemihostPre = 0x01f01013;   // slli x0, x0, 0x1f
constexpr uint32_t kSemihostPost = 0x40705013;  // srai x0, x0, 7
constexpr uint32_t kFail = UINT32_MAX;          // -1
constexpr uint32_t kMaxString = 1u << 20;       // longest string read from the target

// Handles: 0, 1, 2 are the console (stdin, stdout, stderr, as picolibc's raw fds);
// 3 is the ":semihosting-features" pseudo-file.
constexpr uint32_t kFeaturesHandle = 3;
// "SHFB" then one feature byte: SH_EXT_EXIT_EXTENDED (bit 0), SH_EXT_STDOUT_STDERR (bit 1).
constexpr unsigned char kFeatures[5] = {'S', 'H', 'F', 'B', 0x03};

}  // namespace

bool Rv32Core::semihosting_call(StepResult& r) {
  uint32_t pre = 0, post = 0;
  if (!peek(pc_ - 4, 4, pre) || pre != kSemihostPre || !peek(pc_ + 4, 4, post) || post != kSemihostPost)
    return false;

  const uint32_t op = regs_[10];
  const uint32_t arg = regs_[11];
  auto word = [&](unsigned i, uint32_t& v) { return peek(arg + 4 * i, 4, v); };
  auto read_string = [&](uint32_t addr, uint32_t len, std::string& out) {
    out.clear();
    for (uint32_t i = 0; i < len; ++i) {
      uint32_t c;
      if (!peek(addr + i, 1, c)) return false;
      out.push_back(static_cast<char>(c));
    }
    return true;
  };
  uint32_t result = kFail;

  switch (op) {
    case semihost::sys_open: {  // [name, mode, length]
      uint32_t name, mode, len;
      std::string s;
      if (!word(0, name) || !word(1, mode) || !word(2, len) || len > kMaxString || !read_string(name, len, s)) break;
      if (s == ":tt") {
        result = mode < 4 ? 0 : mode < 8 ? 1 : 2;  // read: stdin, write: stdout, append: stderr
      } else if (s == ":semihosting-features" && mode < 4) {
        semihost_features_pos_ = 0;
        result = kFeaturesHandle;
      }
      break;
    }
    case semihost::sys_close: {
      uint32_t h;
      if (word(0, h) && h <= kFeaturesHandle) result = 0;
      break;
    }
    case semihost::sys_writec: {
      uint32_t c;
      if (peek(arg, 1, c)) semihost_->write(std::string(1, static_cast<char>(c)));
      return true;  // a0 is left alone
    }
    case semihost::sys_write0: {
      std::string s;
      for (uint32_t i = 0; i < kMaxString; ++i) {
        uint32_t c;
        if (!peek(arg + i, 1, c) || c == 0) break;
        s.push_back(static_cast<char>(c));
      }
      semihost_->write(s);
      return true;  // a0 is left alone
    }
    case semihost::sys_write: {  // [handle, buffer, length] -> bytes not written
      uint32_t h, buf, len;
      if (!word(0, h) || !word(1, buf) || !word(2, len)) break;
      if (h != 1 && h != 2) {
        result = len;
        break;
      }
      std::string s;
      const uint32_t n = len > kMaxString ? kMaxString : len;
      read_string(buf, n, s);
      semihost_->write(s);
      result = len - static_cast<uint32_t>(s.size());
      break;
    }
    case semihost::sys_read: {  // [handle, buffer, length] -> bytes not read
      uint32_t h, buf, len;
      if (!word(0, h) || !word(1, buf) || !word(2, len)) break;
      if (h == 0) {
        result = len;  // no console input: end of file
      } else if (h == kFeaturesHandle) {
        uint32_t n = 0;
        while (n < len && semihost_features_pos_ < sizeof kFeatures &&
               poke(buf + n, 1, kFeatures[semihost_features_pos_])) {
          ++n;
          ++semihost_features_pos_;
        }
        result = len - n;
      }
      break;
    }
    case semihost::sys_readc: break;  // no console input
    case semihost::sys_iserror: {
      uint32_t status;
      if (word(0, status)) result = static_cast<int32_t>(status) < 0 ? 1 : 0;
      break;
    }
    case semihost::sys_istty: {
      uint32_t h;
      if (word(0, h)) result = h <= 2 ? 1 : 0;
      break;
    }
    case semihost::sys_seek: {  // [handle, position]
      uint32_t h, pos;
      if (word(0, h) && word(1, pos) && h == kFeaturesHandle && pos <= sizeof kFeatures) {
        semihost_features_pos_ = pos;
        result = 0;
      }
      break;
    }
    case semihost::sys_flen: {
      uint32_t h;
      if (word(0, h) && h == kFeaturesHandle) result = sizeof kFeatures;
      break;
    }
    case semihost::sys_errno: result = 0; break;
    case semihost::sys_get_cmdline: {  // [buffer, length]: an empty command line
      uint32_t buf, len;
      if (word(0, buf) && word(1, len) && len >= 1 && poke(buf, 1, 0) && poke(arg + 4, 4, 0)) result = 0;
      break;
    }
    case semihost::sys_exit: {
      // RV32 (like A32): a1 is the reason itself; only ApplicationExit is a success. Some
      // programs pass the 64-bit style block [reason, subcode] instead: a1 that is not a
      // reason code (0x20000..0x20031) but points at ApplicationExit is read that way.
      uint32_t reason = arg, subcode = 0;
      const bool is_reason = arg >= 0x20000 && arg <= 0x20031;
      if (!is_reason && word(0, reason) && reason == semihost::adp_stopped_application_exit && word(1, subcode)) {
        r.exit_code = static_cast<int>(subcode);
      } else {
        r.exit_code = arg == semihost::adp_stopped_application_exit ? 0 : 1;
      }
      r.status = StepStatus::Exit;
      return true;
    }
    case semihost::sys_exit_extended: {  // [reason, subcode]
      uint32_t reason = 0, subcode = 1;
      if (word(0, reason) && reason == semihost::adp_stopped_application_exit && word(1, subcode))
        r.exit_code = static_cast<int>(subcode);
      else
        r.exit_code = 1;
      r.status = StepStatus::Exit;
      return true;
    }
    default: break;  // unknown or unsupported: -1
  }
  regs_[10] = result;
  return true;
}

}  // namespace arborist::vp
