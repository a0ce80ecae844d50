// libFuzzer target: the GDB server's packet parser and command handling
// (vp/debug/src/gdb_server.cpp). The input is what gdb sends: a thread writes it into one end of
// a socketpair and reads the replies; the server runs a session on the other end
// (GdbServer::serve_connection) against a small fake core. Invariants: no crash or hang, the
// session ends with a reason (Killed exactly when the target was killed), the target is asked
// only for registers 0..32 and the server never writes x0, and every reply is framed
// ("$payload#checksum" with the right checksum, or a single '+' / '-').
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <thread>
#include <vector>

#include "arborist/vp/debug/gdb_server.hpp"
#include "fuzz_support.hpp"

using namespace arborist;
using namespace arborist::vp;

namespace {

constexpr uint32_t kMemBase = 0x80000000u;
constexpr uint32_t kMemSize = 4096;

// A core that adds 4 to pc per instruction; pc outside its memory faults, tohost-like address
// 0x80000ff0 exits.
class FakeCore : public DebugTarget {
 public:
  std::array<uint32_t, 33> regs{};
  std::vector<uint8_t> mem = std::vector<uint8_t>(kMemSize);
  bool killed = false;

  uint32_t read_reg(unsigned i) override {
    FUZZ_CHECK(i < 33, "read_reg(" + std::to_string(i) + ")");
    return regs[i];
  }
  void write_reg(unsigned i, uint32_t v) override {
    FUZZ_CHECK(i >= 1 && i < 33, "write_reg(" + std::to_string(i) + ")");
    regs[i] = v;
  }
  bool read_mem(uint32_t addr, uint8_t* out, size_t n) override {
    if (!inside(addr, n)) return false;
    std::memcpy(out, &mem[addr - kMemBase], n);
    return true;
  }
  bool write_mem(uint32_t addr, const uint8_t* in, size_t n) override {
    if (!inside(addr, n)) return false;
    std::memcpy(&mem[addr - kMemBase], in, n);
    return true;
  }
  Stop step() override {
    if (!inside(regs[32], 4)) return {StopReason::Fault, 0};
    regs[32] += 4;
    if (regs[32] == kMemBase + kMemSize - 16) return {StopReason::Exited, static_cast<int>(regs[10])};
    return {StopReason::Step, 0};
  }
  Stop resume(const std::function<bool(uint32_t)>& should_stop) override {
    for (int i = 0; i < 4096; ++i) {
      if (should_stop(regs[32])) return {StopReason::Breakpoint, 0};
      const Stop s = step();
      if (s.reason != StopReason::Step) return s;
    }
    return {StopReason::Interrupted, 0};
  }
  void kill() override { killed = true; }

 private:
  static bool inside(uint32_t addr, size_t n) {
    return addr >= kMemBase && n <= kMemSize && addr - kMemBase <= kMemSize - n;
  }
};

// gdb's end: sends the input, then half-closes; collects every reply until the server closes.
void client(int fd, const uint8_t* data, size_t size, std::string* replies) {
  size_t sent = 0;
  bool writing = true;
  if (size == 0) {
    ::shutdown(fd, SHUT_WR);
    writing = false;
  }
  for (;;) {
    pollfd p{fd, static_cast<short>(POLLIN | (writing ? POLLOUT : 0)), 0};
    if (::poll(&p, 1, -1) < 0) continue;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
      char buf[8192];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      replies->append(buf, static_cast<size_t>(n));
    }
    if (writing && (p.revents & POLLOUT)) {
      const ssize_t n = ::send(fd, data + sent, std::min<size_t>(size - sent, 4096), MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) sent += static_cast<size_t>(n);
      if (n < 0 && errno != EAGAIN && errno != EINTR) sent = size;  // the server is gone
      if (sent == size) {
        ::shutdown(fd, SHUT_WR);
        writing = false;
      }
    }
  }
  ::close(fd);
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

void check_framing(const std::string& r) {
  size_t i = 0;
  while (i < r.size()) {
    if (r[i] == '+' || r[i] == '-') {
      ++i;
      continue;
    }
    FUZZ_CHECK(r[i] == '$', "reply stream: '" + std::string(1, r[i]) + "' outside a packet");
    const size_t hash = r.find('#', i + 1);
    FUZZ_CHECK(hash != std::string::npos && hash + 2 < r.size(), "reply stream: a packet without its checksum");
    uint8_t sum = 0;
    for (size_t k = i + 1; k < hash; ++k) {
      FUZZ_CHECK(r[k] != '$', "reply stream: '$' inside a packet");
      sum = static_cast<uint8_t>(sum + static_cast<uint8_t>(r[k]));
    }
    const int h1 = hex(r[hash + 1]), h2 = hex(r[hash + 2]);
    FUZZ_CHECK(h1 >= 0 && h2 >= 0 && ((h1 << 4) | h2) == sum, "reply stream: a wrong checksum");
    i = hash + 3;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  int fds[2];
  FUZZ_CHECK(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) == 0, "socketpair failed");
  FakeCore core;
  core.regs[32] = kMemBase;
  std::string replies;
  std::thread gdb(client, fds[1], data, size, &replies);
  GdbServer::SessionEnd end = GdbServer::SessionEnd::None;
  {
    GdbServer server(core, 0);
    server.set_ack_timeout_ms(50);
    end = server.serve_connection(fds[0]);
    FUZZ_CHECK(server.end_reason() == end, "end_reason differs from what serve_connection returned");
  }
  gdb.join();
  FUZZ_CHECK(end != GdbServer::SessionEnd::None && end != GdbServer::SessionEnd::Shutdown, "no session end");
  FUZZ_CHECK((end == GdbServer::SessionEnd::Killed) == core.killed, "killed without Killed, or the reverse");
  check_framing(replies);
  return 0;
}
