// The GDB remote serial protocol server against a fake CPU: (a) an in-test RSP client over a
// loopback socket, (b) gdb-multiarch in batch mode. Every socket is on 127.0.0.1 and every wait
// is bounded (SO_RCVTIMEO, future::wait_for, `timeout` around gdb).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <future>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "arborist/vp/debug/gdb_server.hpp"

namespace arborist::vp {
namespace {

using namespace std::chrono_literals;
using SessionEnd = GdbServer::SessionEnd;

constexpr uint32_t kMemBase = 0x80000000;
constexpr uint32_t kMemSize = 0x1000;

// A tiny fake CPU: pc advances by 4 each step, a memory array at 0x80000000, exit after N steps.
class FakeCpu : public DebugTarget {
 public:
  FakeCpu() : mem(kMemSize, 0) {
    for (unsigned i = 1; i < 32; ++i) regs[i] = 0x1000 + i;
    regs[2] = kMemBase + 0x800;  // sp inside memory, for gdb's frame analysis
    regs[1] = 0;
    regs[32] = kMemBase;
    const uint32_t words[] = {0x00000013, 0x00100093, 0x00200113, 0x00308193};  // nop; addi x1..x3
    for (size_t w = 0; w < kMemSize / 4; ++w) {
      const uint32_t v = w < 4 ? words[w] : 0x00000013;
      for (int b = 0; b < 4; ++b) mem[4 * w + b] = static_cast<uint8_t>(v >> (8 * b));
    }
  }

  uint32_t read_reg(unsigned i) override { return i == 0 ? 0 : i < 33 ? regs[i] : 0; }
  void write_reg(unsigned i, uint32_t v) override {
    if (i > 0 && i < 33) regs[i] = v;
  }
  bool read_mem(uint32_t addr, uint8_t* out, size_t n) override {
    if (addr < kMemBase || uint64_t{addr} + n > uint64_t{kMemBase} + kMemSize) return false;
    std::memcpy(out, &mem[addr - kMemBase], n);
    return true;
  }
  bool write_mem(uint32_t addr, const uint8_t* in, size_t n) override {
    if (addr < kMemBase || uint64_t{addr} + n > uint64_t{kMemBase} + kMemSize) return false;
    std::memcpy(&mem[addr - kMemBase], in, n);
    return true;
  }
  bool read_csr(uint16_t csr, uint32_t& v) override {
    const auto it = csrs.find(csr);
    if (it == csrs.end()) return false;
    v = it->second;
    return true;
  }
  bool write_csr(uint16_t csr, uint32_t v) override {
    if (!csrs.count(csr) || read_only_csrs.count(csr)) return false;
    csrs[csr] = v;
    return true;
  }
  bool add_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) override {
    if (!can_watch) return false;
    watches.push_back({kind, addr, len});
    return true;
  }
  bool remove_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) override {
    for (auto it = watches.begin(); it != watches.end(); ++it) {
      if (it->kind == kind && it->addr == addr && it->len == len) {
        watches.erase(it);
        return true;
      }
    }
    return false;
  }
  bool monitor(const std::string& cmd, std::string& out) override {
    monitor_commands.push_back(cmd);
    if (cmd.rfind("echo ", 0) == 0) {
      out = cmd.substr(5) + "\n";
      return true;
    }
    if (cmd == "big") {
      for (int i = 0; i < 3000; ++i) out += "line " + std::to_string(i) + " of the big output\n";
      return true;
    }
    return false;
  }
  Stop step() override {
    if (fault_pc && regs[32] == *fault_pc) return {StopReason::Fault, 0};
    // The instruction's data access (if any): a watched one stops before it is made.
    const auto acc = accesses.find(regs[32]);
    if (acc != accesses.end()) {
      const Access& a = acc->second;
      for (const Watch& w : watches) {
        if (a.write ? w.kind == WatchKind::Read : w.kind == WatchKind::Write) continue;
        const uint64_t lo = std::max<uint64_t>(a.addr, w.addr);
        const uint64_t hi = std::min<uint64_t>(a.addr + a.size, w.addr + w.len);
        if (lo < hi) {
          Stop s{StopReason::Watchpoint, 0};
          s.watch_kind = w.kind;
          s.watch_addr = static_cast<uint32_t>(lo);
          return s;
        }
      }
      if (a.write) ++mem[a.addr - kMemBase];  // the store adds 1 to its first byte
    }
    regs[32] += 4;
    ++steps;
    if (steps >= exit_after) return {StopReason::Exited, exit_code};
    return {StopReason::Step, 0};
  }
  Stop resume(const std::function<bool(uint32_t)>& should_stop) override {
    ++resumes;
    for (;;) {
      if (should_stop(regs[32])) return {StopReason::Breakpoint, 0};
      const Stop s = step();
      if (s.reason != StopReason::Step) return s;
    }
  }
  void kill() override { killed = true; }

  uint32_t regs[33] = {};
  std::vector<uint8_t> mem;
  uint64_t steps = 0;
  uint64_t exit_after = UINT64_MAX;
  int exit_code = 0;
  std::optional<uint32_t> fault_pc;
  int resumes = 0;
  std::atomic<bool> killed{false};
  std::map<uint16_t, uint32_t> csrs;
  std::set<uint16_t> read_only_csrs;
  struct Access {
    bool write;
    uint32_t addr, size;
  };
  std::map<uint32_t, Access> accesses;  // pc -> the data access of the instruction there
  struct Watch {
    WatchKind kind;
    uint32_t addr, len;
  };
  bool can_watch = false;
  std::vector<Watch> watches;
  std::vector<std::string> monitor_commands;
};

// The server on port 0 with serve() on its own thread; the destructor always stops and joins it.
class ServerRunner {
 public:
  explicit ServerRunner(FakeCpu& cpu) : server(cpu, 0) {
    server.listen();
    done_ = result_.get_future();
    thread_ = std::thread([this] {
      try {
        result_.set_value(server.serve());
      } catch (...) {
        result_.set_exception(std::current_exception());
      }
    });
  }
  ~ServerRunner() {
    server.shutdown();
    thread_.join();
  }
  // How serve() ended, waiting at most `limit`; nullopt if it is still running.
  std::optional<SessionEnd> wait(std::chrono::milliseconds limit = 5000ms) {
    if (done_.wait_for(limit) != std::future_status::ready) return std::nullopt;
    return done_.get();
  }
  uint16_t port() const { return server.port(); }
  GdbServer server;

 private:
  std::promise<SessionEnd> result_;
  std::future<SessionEnd> done_;
  std::thread thread_;
};

std::string checksum(const std::string& payload) {
  unsigned sum = 0;
  for (unsigned char c : payload) sum += c;
  char buf[3];
  std::snprintf(buf, sizeof buf, "%02x", sum & 0xff);
  return buf;
}

// A minimal RSP client. Reads time out after 5 s.
class RspClient {
 public:
  explicit RspClient(uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    timeval tv{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RspClient() { close(); }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool connected() const { return connected_; }

  void send_raw(const std::string& s) { ASSERT_EQ(::send(fd_, s.data(), s.size(), MSG_NOSIGNAL), ssize_t(s.size())); }
  static std::string frame(const std::string& payload) { return "$" + payload + "#" + checksum(payload); }

  // One byte; nullopt on timeout or close.
  std::optional<char> read_byte() {
    if (pos_ == buf_.size()) {
      buf_.resize(4096);
      const ssize_t n = ::recv(fd_, buf_.data(), buf_.size(), 0);
      if (n <= 0) {
        buf_.clear();
        pos_ = 0;
        eof_ = n == 0;
        return std::nullopt;
      }
      buf_.resize(static_cast<size_t>(n));
      pos_ = 0;
    }
    return buf_[pos_++];
  }

  // Sends a packet; in ack mode expects the server's '+'.
  bool send_packet(const std::string& payload) {
    send_raw(frame(payload));
    if (!ack_mode) return true;
    const std::optional<char> c = read_byte();
    return c && *c == '+';
  }

  // Reads one packet (checking its checksum) and, in ack mode, acks it ('+') unless ack is false.
  std::optional<std::string> recv_packet(bool ack = true) {
    std::optional<char> c;
    do {
      c = read_byte();
      if (!c) return std::nullopt;
    } while (*c != '$');
    std::string data;
    for (;;) {
      c = read_byte();
      if (!c) return std::nullopt;
      if (*c == '#') break;
      data += *c;
    }
    std::string cs;
    for (int i = 0; i < 2; ++i) {
      c = read_byte();
      if (!c) return std::nullopt;
      cs += *c;
    }
    if (cs != checksum(data)) ++bad_checksums;
    if (ack_mode && ack) send_raw("+");
    return data;
  }

  std::string request(const std::string& payload) {
    if (!send_packet(payload)) return "<no ack>";
    const std::optional<std::string> r = recv_packet();
    return r ? *r : "<no reply>";
  }

  // True when the server closes the connection within the read timeout.
  bool wait_closed() {
    while (read_byte()) {
    }
    return eof_;
  }

  bool ack_mode = true;
  int bad_checksums = 0;

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool eof_ = false;
  std::vector<char> buf_;
  size_t pos_ = 0;
};

std::string le32(uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%02x%02x%02x%02x", v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff, v >> 24);
  return buf;
}

bool contains(const std::string& s, const std::string& needle) { return s.find(needle) != std::string::npos; }

// True when some line of `out` is exactly these whitespace-separated words.
bool has_line(const std::string& out, const std::vector<std::string>& words) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream ws(line);
    std::vector<std::string> got;
    for (std::string w; ws >> w;) got.push_back(w);
    if (got == words) return true;
  }
  return false;
}

// A connected session (ack mode, swbreak negotiated).
struct Session {
  FakeCpu cpu;
  std::optional<ServerRunner> runner;
  std::optional<RspClient> client;
  explicit Session(bool negotiate = true) {
    runner.emplace(cpu);
    client.emplace(runner->port());
    EXPECT_TRUE(client->connected());
    if (negotiate) {
      EXPECT_TRUE(contains(client->request("qSupported:multiprocess+;swbreak+;hwbreak+"), "swbreak+"));
    }
  }
  std::string rq(const std::string& p) { return client->request(p); }
};

TEST(GdbServer, ListensOnLoopbackAndReportsThePort) {
  FakeCpu cpu;
  GdbServer server(cpu, 0);
  ::testing::internal::CaptureStderr();
  server.listen();
  server.listen();  // idempotent
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_NE(server.port(), 0);
  EXPECT_TRUE(contains(err, "gdb server listening on 127.0.0.1:" + std::to_string(server.port()) + "\n")) << err;
  EXPECT_EQ(server.end_reason(), SessionEnd::None);
  server.shutdown();  // before serve(): it returns at once
  EXPECT_EQ(server.serve(), SessionEnd::Shutdown);
  EXPECT_EQ(server.end_reason(), SessionEnd::Shutdown);
  EXPECT_THROW(server.serve(), GdbServerError);
}

// serve_connection(): the same session on a socket the caller connected (here a socketpair),
// with nothing on stderr; it runs once, and not after serve().
TEST(GdbServer, ServeConnectionRunsASessionOnAConnectedSocket) {
  FakeCpu cpu;
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds), 0);
  const std::string req = "$QStartNoAckMode#b0+$p20#d2$k#6b";
  ASSERT_EQ(::send(fds[1], req.data(), req.size(), MSG_NOSIGNAL), static_cast<ssize_t>(req.size()));
  GdbServer server(cpu, 0);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(server.serve_connection(fds[0]), SessionEnd::Killed);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(server.end_reason(), SessionEnd::Killed);
  EXPECT_TRUE(cpu.killed);
  std::string got;
  char buf[256];
  ssize_t n;
  while ((n = ::recv(fds[1], buf, sizeof buf, 0)) > 0) got.append(buf, static_cast<size_t>(n));
  ::close(fds[1]);
  EXPECT_EQ(got, "+$OK#9a$00000080#88");  // the ack and OK of QStartNoAckMode, then pc
  int again[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, again), 0);
  EXPECT_THROW(server.serve_connection(again[0]), GdbServerError);
  ::close(again[1]);
}

TEST(GdbServer, PortInUseNamesThePort) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(fd, 1), 0);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const uint16_t busy = ntohs(a.sin_port);
  FakeCpu cpu;
  GdbServer server(cpu, busy);
  try {
    server.serve();
    ADD_FAILURE() << "listened on a busy port";
  } catch (const GdbServerError& e) {
    EXPECT_TRUE(contains(e.what(), "127.0.0.1:" + std::to_string(busy))) << e.what();
    EXPECT_TRUE(contains(e.what(), "in use")) << e.what();
  }
  ::close(fd);
}

TEST(GdbServer, ShutdownWhileWaitingForAClient) {
  FakeCpu cpu;
  ServerRunner runner(cpu);
  EXPECT_EQ(runner.wait(100ms), std::nullopt);
  runner.server.shutdown();
  EXPECT_EQ(runner.wait(), SessionEnd::Shutdown);
}

TEST(GdbServer, ChecksumsAndAcks) {
  Session s(false);
  RspClient& c = *s.client;
  c.send_raw("$g#00");  // wrong checksum: nacked, not answered
  EXPECT_EQ(c.read_byte(), '-');
  c.send_raw("$?#zz");  // not even hex
  EXPECT_EQ(c.read_byte(), '-');
  c.send_raw("+++junk");  // stray acks and noise between packets are ignored
  const std::string reply = c.request("?");
  EXPECT_EQ(reply, "T05thread:1;");
  // A nacked reply is sent again, identically.
  ASSERT_TRUE(c.send_packet("p20"));
  const std::optional<std::string> first = c.recv_packet(false);
  ASSERT_TRUE(first);
  c.send_raw("-");
  const std::optional<std::string> again = c.recv_packet(true);
  EXPECT_EQ(again, first);
  EXPECT_EQ(*first, le32(kMemBase));
  EXPECT_EQ(c.bad_checksums, 0);
  EXPECT_EQ(s.rq("k"), "<no reply>");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Killed);
}

TEST(GdbServer, QSupportedAndTargetDescription) {
  Session s(false);
  const std::string sup = s.rq("qSupported:multiprocess+;swbreak+;xmlRegisters=i386");
  EXPECT_TRUE(contains(sup, "PacketSize=4000")) << sup;
  EXPECT_TRUE(contains(sup, "swbreak+")) << sup;
  EXPECT_TRUE(contains(sup, "qXfer:features:read+")) << sup;
  const std::string& xml = GdbServer::target_xml();
  EXPECT_TRUE(contains(xml, "<architecture>riscv:rv32</architecture>"));
  EXPECT_TRUE(contains(xml, "<feature name=\"org.gnu.gdb.riscv.cpu\">"));
  size_t regs = 0;
  for (size_t p = xml.find("<reg "); p != std::string::npos; p = xml.find("<reg ", p + 1)) ++regs;
  size_t ncsr = 0;
  GdbServer::csr_list(ncsr);
  EXPECT_EQ(ncsr, 13u);
  EXPECT_EQ(regs, 33u + ncsr);
  EXPECT_TRUE(contains(xml, "name=\"pc\" bitsize=\"32\" type=\"code_ptr\" regnum=\"32\""));
  // The CSR feature, gdb's numbering: 65 + the CSR's number.
  EXPECT_TRUE(contains(xml, "<feature name=\"org.gnu.gdb.riscv.csr\">"));
  for (const auto& [name, regnum] : std::vector<std::pair<std::string, unsigned>>{
           {"mstatus", 65 + 0x300}, {"mie", 65 + 0x304}, {"mtvec", 65 + 0x305}, {"mscratch", 65 + 0x340},
           {"mepc", 65 + 0x341}, {"mcause", 65 + 0x342}, {"mtval", 65 + 0x343}, {"mip", 65 + 0x344},
           {"mcycle", 65 + 0xb00}, {"minstret", 65 + 0xb02}}) {
    EXPECT_TRUE(contains(xml, "<reg name=\"" + name + "\" bitsize=\"32\" type=\"int\" regnum=\"" +
                                  std::to_string(regnum) + "\" group=\"csr\"/>"))
        << name;
  }

  EXPECT_EQ(s.rq("qXfer:features:read:target.xml:0,fff"), "l" + xml);
  std::string chunks;
  for (size_t off = 0;; off += 0x40) {
    char req[64];
    std::snprintf(req, sizeof req, "qXfer:features:read:target.xml:%zx,40", off);
    const std::string r = s.rq(req);
    ASSERT_FALSE(r.empty());
    ASSERT_TRUE(r[0] == 'm' || r[0] == 'l') << r;
    chunks += r.substr(1);
    if (r[0] == 'l') break;
    ASSERT_LT(off, 0x10000u);
  }
  EXPECT_EQ(chunks, xml);
  EXPECT_EQ(s.rq("qXfer:features:read:other.xml:0,fff")[0], 'E');
  EXPECT_EQ(s.rq("qXfer:features:read:target.xml:ffff,10")[0], 'E');
}

TEST(GdbServer, RegistersGGAndPP) {
  Session s;
  const std::string g = s.rq("g");
  ASSERT_EQ(g.size(), 33u * 8);
  EXPECT_EQ(g.substr(0, 8), "00000000");
  EXPECT_EQ(g.substr(5 * 8, 8), le32(0x1005));
  EXPECT_EQ(g.substr(31 * 8, 8), le32(0x101f));
  EXPECT_EQ(g.substr(32 * 8, 8), le32(kMemBase));
  EXPECT_EQ(s.rq("p20"), le32(kMemBase));
  EXPECT_EQ(s.rq("p5"), le32(0x1005));
  EXPECT_EQ(s.rq("p21")[0], 'E');
  EXPECT_EQ(s.rq("pzz")[0], 'E');
  EXPECT_EQ(s.rq("P5=efbeadde"), "OK");
  EXPECT_EQ(s.rq("p5"), "efbeadde");
  EXPECT_EQ(s.rq("P0=ffffffff"), "OK");  // x0 stays 0
  EXPECT_EQ(s.rq("p0"), "00000000");
  EXPECT_EQ(s.rq("P5=12")[0], 'E');
  // G: write them all, read them back.
  std::string all;
  for (unsigned i = 0; i < 33; ++i) all += le32(i == 0 ? 0 : 0xa0000000u + i);
  EXPECT_EQ(s.rq("G" + all), "OK");
  EXPECT_EQ(s.rq("g"), all);
  EXPECT_EQ(s.rq("G123")[0], 'E');
  EXPECT_EQ(s.rq("D"), "OK");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Detached);
  EXPECT_EQ(s.cpu.regs[5], 0xa0000005u);
  EXPECT_EQ(s.cpu.regs[32], 0xa0000020u);
  EXPECT_FALSE(s.cpu.killed);
}

TEST(GdbServer, MemoryReadAndWrite) {
  Session s;
  EXPECT_EQ(s.rq("m80000000,8"), "1300000093001000");
  EXPECT_EQ(s.rq("m80000ffc,8"), "13000000");  // the readable prefix
  EXPECT_EQ(s.rq("m90000000,4"), "E0e");
  EXPECT_EQ(s.rq("m80000000"), "E01");
  EXPECT_EQ(s.rq("M80000010,4:01020304"), "OK");
  EXPECT_EQ(s.rq("m80000010,4"), "01020304");
  EXPECT_EQ(s.rq("M90000000,1:ff"), "E0e");
  EXPECT_EQ(s.rq("M80000010,2:01"), "E01");  // length mismatch
  // X: binary, with '#', '$', '}' and '*' escaped as '}' + (byte ^ 0x20).
  EXPECT_EQ(s.rq("X80000020,0:"), "OK");
  const std::string bin = std::string("X80000020,5:") + "}\x03}\x04}]}\x0a" + "A";
  EXPECT_EQ(s.rq(bin), "OK");
  EXPECT_EQ(s.rq("m80000020,5"), "23247d2a41");
  EXPECT_EQ(s.cpu.mem[0x20], '#');
}

TEST(GdbServer, BreakpointContinueAndStep) {
  Session s;
  EXPECT_EQ(s.rq("Z0,80000010,2"), "OK");
  const std::string stop = s.rq("c");
  EXPECT_EQ(stop, "T05swbreak:;thread:1;20:" + le32(0x80000010) + ";");
  EXPECT_EQ(s.rq("p20"), le32(0x80000010));
  EXPECT_EQ(s.cpu.steps, 4u);
  // A step is a plain SIGTRAP.
  EXPECT_EQ(s.rq("s"), "T05thread:1;20:" + le32(0x80000014) + ";");
  EXPECT_EQ(s.cpu.steps, 5u);
  // Continue from a breakpoint: its instruction runs first, then the next breakpoint stops.
  EXPECT_EQ(s.rq("P20=" + le32(0x80000010)), "OK");
  EXPECT_EQ(s.rq("Z0,80000018,2"), "OK");
  EXPECT_TRUE(contains(s.rq("c"), "swbreak:;thread:1;20:" + le32(0x80000018)));
  // Removed breakpoints no longer stop; Z1 works like Z0; c ADDR starts there.
  EXPECT_EQ(s.rq("z0,80000010,2"), "OK");
  EXPECT_EQ(s.rq("z0,80000018,2"), "OK");
  EXPECT_EQ(s.rq("Z1,80000040,2"), "OK");
  EXPECT_TRUE(contains(s.rq("c80000020"), "20:" + le32(0x80000040)));
  EXPECT_EQ(s.rq("Z2,80000040,4"), "");  // watchpoints: unsupported
  EXPECT_EQ(s.rq("?"), "T05swbreak:;thread:1;20:" + le32(0x80000040) + ";");
  EXPECT_EQ(s.rq("k"), "<no reply>");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Killed);
  EXPECT_TRUE(s.cpu.killed);
}

TEST(GdbServer, VContStepAndContinue) {
  Session s;
  const std::string v = s.rq("vCont?");
  EXPECT_TRUE(contains(v, ";s")) << v;
  EXPECT_TRUE(contains(v, ";c")) << v;
  EXPECT_EQ(s.rq("vCont;s:1"), "T05thread:1;20:" + le32(0x80000004) + ";");
  EXPECT_EQ(s.rq("vCont;s:1;c"), "T05thread:1;20:" + le32(0x80000008) + ";");
  EXPECT_EQ(s.rq("Z0,80000020,2"), "OK");
  EXPECT_TRUE(contains(s.rq("vCont;c"), "swbreak:;"));
  EXPECT_EQ(s.rq("p20"), le32(0x80000020));
  EXPECT_EQ(s.rq("vCont;x")[0], 'E');
}

TEST(GdbServer, ThreadAndMiscQueries) {
  Session s;
  EXPECT_EQ(s.rq("qfThreadInfo"), "m1");
  EXPECT_EQ(s.rq("qsThreadInfo"), "l");
  EXPECT_EQ(s.rq("qC"), "QC1");
  EXPECT_EQ(s.rq("qAttached"), "1");
  EXPECT_EQ(s.rq("Hg0"), "OK");
  EXPECT_EQ(s.rq("Hc-1"), "OK");
  EXPECT_EQ(s.rq("T1"), "OK");
  EXPECT_EQ(s.rq("qSymbol::"), "OK");
  EXPECT_EQ(s.rq("qTStatus"), "");
  EXPECT_EQ(s.rq("vMustReplyEmpty"), "");
  EXPECT_EQ(s.rq("!"), "");
}

TEST(GdbServer, KillClosesTheSessionAndTellsTheTarget) {
  Session s;
  ASSERT_TRUE(s.client->send_packet("k"));
  EXPECT_TRUE(s.client->wait_closed());
  EXPECT_EQ(s.runner->wait(), SessionEnd::Killed);
  EXPECT_TRUE(s.cpu.killed);
}

TEST(GdbServer, VKillToo) {
  Session s;
  EXPECT_EQ(s.rq("vKill;1"), "OK");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Killed);
  EXPECT_TRUE(s.cpu.killed);
}

TEST(GdbServer, DetachRepliesOkAndCloses) {
  Session s;
  EXPECT_EQ(s.rq("D"), "OK");
  EXPECT_TRUE(s.client->wait_closed());
  EXPECT_EQ(s.runner->wait(), SessionEnd::Detached);
  EXPECT_FALSE(s.cpu.killed);
}

TEST(GdbServer, ExitSendsW) {
  Session s;
  s.cpu.exit_after = 5;
  s.cpu.exit_code = 3;
  EXPECT_EQ(s.rq("c"), "W03");
  EXPECT_TRUE(s.client->wait_closed());
  EXPECT_EQ(s.runner->wait(), SessionEnd::Exited);
  EXPECT_EQ(s.cpu.steps, 5u);
}

TEST(GdbServer, ExitOnAStep) {
  Session s;
  s.cpu.exit_after = 1;
  s.cpu.exit_code = 258;  // modulo 256
  EXPECT_EQ(s.rq("s"), "W02");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Exited);
}

TEST(GdbServer, FaultIsSigsegv) {
  Session s;
  s.cpu.fault_pc = 0x8000000c;
  EXPECT_EQ(s.rq("c"), "T0bthread:1;20:" + le32(0x8000000c) + ";");
}

TEST(GdbServer, CtrlCInterruptsARunningTarget) {
  Session s;  // the fake never exits
  ASSERT_TRUE(s.client->send_packet("c"));
  std::this_thread::sleep_for(50ms);
  s.client->send_raw("\x03");
  const std::optional<std::string> stop = s.client->recv_packet();
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->substr(0, 3), "T02") << *stop;
  EXPECT_GT(s.cpu.steps, 0u);
  // The session goes on.
  EXPECT_EQ(s.rq("p20"), le32(s.cpu.regs[32]));
  EXPECT_EQ(s.rq("?").substr(0, 3), "T02");
  EXPECT_EQ(s.rq("s").substr(0, 3), "T05");
  EXPECT_EQ(s.rq("D"), "OK");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Detached);
}

TEST(GdbServer, ClientClosingWhileRunning) {
  Session s;
  ASSERT_TRUE(s.client->send_packet("c"));
  std::this_thread::sleep_for(20ms);
  s.client->close();
  EXPECT_EQ(s.runner->wait(), SessionEnd::Disconnected);
  EXPECT_FALSE(s.cpu.killed);
}

TEST(GdbServer, ClientClosingWhileStopped) {
  Session s;
  s.client->close();
  EXPECT_EQ(s.runner->wait(), SessionEnd::Disconnected);
}

TEST(GdbServer, ShutdownWhileRunning) {
  Session s;
  ASSERT_TRUE(s.client->send_packet("c"));
  std::this_thread::sleep_for(20ms);
  s.runner->server.shutdown();
  EXPECT_EQ(s.runner->wait(), SessionEnd::Shutdown);
}

TEST(GdbServer, NoAckMode) {
  Session s;
  EXPECT_EQ(s.rq("QStartNoAckMode"), "OK");
  s.client->ack_mode = false;
  s.client->send_raw(RspClient::frame("p20"));
  std::string raw;
  for (int i = 0; i < 12; ++i) raw += s.client->read_byte().value_or('?');
  EXPECT_EQ(raw, RspClient::frame(le32(kMemBase)));  // no '+' before the reply
  s.client->send_raw(RspClient::frame("?"));
  EXPECT_EQ(s.client->recv_packet(), "T05thread:1;");
  EXPECT_EQ(s.rq("g").size(), 33u * 8);
  EXPECT_EQ(s.rq("qC"), "QC1");
  EXPECT_EQ(s.client->bad_checksums, 0);
}

// Malformed requests get an error or the empty reply, never a crash or silence.
TEST(GdbServer, SurvivesMalformedRequests) {
  Session s;
  std::mt19937 rng(7);
  const std::string heads[] = {"g", "G", "p", "P", "m", "M", "X", "Z", "z", "q", "Q", "H", "T", "?", "qXfer:features:read:",
                               "qXfer:features:read:target.xml:", "Z0,", "M8000", "X80000000,", "P20=", "vCont"};
  const std::string alphabet = "0123456789abcdefABCDEF,:;=-}xyz80000fff\x01";
  for (int i = 0; i < 1500; ++i) {
    std::string p = heads[rng() % std::size(heads)];
    const size_t n = rng() % 24;
    for (size_t k = 0; k < n; ++k) p += alphabet[rng() % alphabet.size()];
    if (p.rfind("vCont", 0) == 0) p = "vCont?";  // nothing that resumes the never-ending fake
    const std::string r = s.rq(p);
    ASSERT_NE(r, "<no reply>") << p;
    ASSERT_NE(r, "<no ack>") << p;
  }
  EXPECT_EQ(s.rq("qC"), "QC1");
  EXPECT_EQ(s.client->bad_checksums, 0);
}

std::string hex_of(const std::string& text) {
  std::string h;
  char b[3];
  for (unsigned char c : text) {
    std::snprintf(b, sizeof b, "%02x", c);
    h += b;
  }
  return h;
}

TEST(GdbServer, CsrsReadAndWrite) {
  Session s;
  s.cpu.csrs = {{0x300, 0x1880}, {0x342, 0x80000007}, {0xb00, 12345}, {0x344, 0x80}};
  s.cpu.read_only_csrs = {0x344};
  EXPECT_EQ(s.rq("p341"), le32(0x1880));  // 65 + 0x300 = 0x341: mstatus
  EXPECT_EQ(s.rq("p383"), le32(0x80000007));  // mcause
  EXPECT_EQ(s.rq("pb41"), le32(12345));  // mcycle
  EXPECT_EQ(s.rq("P341=08000000"), "OK");
  EXPECT_EQ(s.cpu.csrs[0x300], 8u);
  EXPECT_EQ(s.rq("p341"), "08000000");
  EXPECT_EQ(s.rq("P385=00000000")[0], 'E');  // mip: read-only here
  EXPECT_EQ(s.cpu.csrs[0x344], 0x80u);
  EXPECT_EQ(s.rq("p384"), "xxxxxxxx");  // a CSR the target does not have: unavailable
  EXPECT_EQ(s.rq("P384=01000000")[0], 'E');
  EXPECT_EQ(s.rq("p21"), "E01");    // between pc and the CSRs: no register
  EXPECT_EQ(s.rq("p1041"), "E01");  // past the last CSR
  EXPECT_EQ(s.rq("p40"), "E01");
  EXPECT_EQ(s.rq("g").size(), 33u * 8);  // g holds x0..x31 and pc; gdb reads CSRs with p
}

TEST(GdbServer, WatchpointsStopBeforeTheAccess) {
  Session s;
  s.cpu.can_watch = true;
  s.cpu.accesses[0x80000010] = {true, 0x80000100, 4};   // sw
  s.cpu.accesses[0x80000020] = {false, 0x80000103, 1};  // lb
  s.cpu.accesses[0x80000030] = {true, 0x80000200, 2};   // sh
  const uint8_t before = s.cpu.mem[0x100];
  EXPECT_EQ(s.rq("Z2,80000100,4"), "OK");
  EXPECT_EQ(s.cpu.watches.size(), 1u);
  // The store at 0x80000010 stops before it is made: pc there, memory unchanged.
  EXPECT_EQ(s.rq("c"), "T05watch:80000100;thread:1;20:" + le32(0x80000010) + ";");
  EXPECT_EQ(s.cpu.steps, 4u);
  EXPECT_EQ(s.cpu.mem[0x100], before);
  // As gdb does next: remove, step over it, reinsert.
  EXPECT_EQ(s.rq("z2,80000100,4"), "OK");
  EXPECT_TRUE(s.cpu.watches.empty());
  EXPECT_EQ(s.rq("s"), "T05thread:1;20:" + le32(0x80000014) + ";");
  EXPECT_EQ(s.cpu.mem[0x100], before + 1);
  EXPECT_EQ(s.rq("Z2,80000100,4"), "OK");
  // A write watchpoint ignores the byte load of 0x80000103; a read one sees it (at that byte).
  EXPECT_EQ(s.rq("Z3,80000100,4"), "OK");
  EXPECT_EQ(s.rq("c"), "T05rwatch:80000103;thread:1;20:" + le32(0x80000020) + ";");
  EXPECT_EQ(s.rq("z3,80000100,4"), "OK");
  EXPECT_EQ(s.rq("z2,80000100,4"), "OK");
  // An access watchpoint on one byte inside the halfword store; a step onto it stops too.
  EXPECT_EQ(s.rq("Z4,80000201,1"), "OK");
  EXPECT_EQ(s.rq("c"), "T05awatch:80000201;thread:1;20:" + le32(0x80000030) + ";");
  EXPECT_EQ(s.rq("s"), "T05awatch:80000201;thread:1;20:" + le32(0x80000030) + ";");
  EXPECT_EQ(s.rq("z4,80000201,1"), "OK");
  // Next to the range, not in it: no stop (the fake runs to its exit).
  EXPECT_EQ(s.rq("Z4,80000202,2"), "OK");
  EXPECT_EQ(s.rq("Z4,800001fe,2"), "OK");
  EXPECT_EQ(s.rq("Z0,80000040,2"), "OK");
  EXPECT_TRUE(contains(s.rq("c"), "swbreak:;thread:1;20:" + le32(0x80000040)));
  // Removing twice, or what was never set, is fine; bad requests are errors.
  EXPECT_EQ(s.rq("z2,80000100,4"), "OK");
  EXPECT_EQ(s.rq("Z2,80000100,0")[0], 'E');
  EXPECT_EQ(s.rq("Z2,ffffffff,2")[0], 'E');
  EXPECT_EQ(s.rq("Z3,zz,4")[0], 'E');
  EXPECT_EQ(s.rq("Z9,80000100,4"), "");  // no such type
  // The session's end takes its watchpoints off the target.
  EXPECT_EQ(s.cpu.watches.size(), 2u);
  EXPECT_EQ(s.rq("D"), "OK");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Detached);
  EXPECT_TRUE(s.cpu.watches.empty());
}

TEST(GdbServer, WatchpointsUnsupportedByTheTarget) {
  Session s;  // can_watch false
  EXPECT_EQ(s.rq("Z2,80000100,4"), "");
  EXPECT_EQ(s.rq("Z3,80000100,4"), "");
  EXPECT_EQ(s.rq("Z4,80000100,4"), "");
}

// qRcmd: the output comes as 'O' packets (hex), then OK.
std::string monitor(RspClient& c, const std::string& cmd, int* packets = nullptr) {
  if (!c.send_packet("qRcmd," + hex_of(cmd))) return "<no ack>";
  std::string out;
  for (int n = 0;; ++n) {
    const std::optional<std::string> r = c.recv_packet();
    if (!r) return "<no reply>";
    if (*r == "OK") {
      if (packets) *packets = n;
      return out;
    }
    if (r->empty() || (*r)[0] != 'O') return "<unexpected " + *r + ">";
    for (size_t i = 1; i + 1 < r->size(); i += 2) out += static_cast<char>(std::stoi(r->substr(i, 2), nullptr, 16));
  }
}

TEST(GdbServer, MonitorCommands) {
  Session s;
  EXPECT_EQ(monitor(*s.client, "echo hello there"), "hello there\n");
  EXPECT_EQ(monitor(*s.client, "  echo trimmed  "), "trimmed\n");
  EXPECT_EQ(s.cpu.monitor_commands.back(), "echo trimmed");
  EXPECT_TRUE(contains(monitor(*s.client, "frobnicate"), "unknown command 'frobnicate'"));
  EXPECT_TRUE(contains(monitor(*s.client, ""), "no command"));
  int packets = 0;
  const std::string big = monitor(*s.client, "big", &packets);
  std::string expected;
  for (int i = 0; i < 3000; ++i) expected += "line " + std::to_string(i) + " of the big output\n";
  EXPECT_EQ(big, expected);
  EXPECT_GT(packets, 4);  // split to fit the packet size
  EXPECT_EQ(s.rq("qRcmd,zz"), "E01");
  EXPECT_EQ(s.rq("qC"), "QC1");
}

// serve() again after a detach: a new client gets a fresh session on the same port.
TEST(GdbServer, ANewSessionAfterADetach) {
  FakeCpu cpu;
  cpu.can_watch = true;
  GdbServer server(cpu, 0);
  server.listen();
  const uint16_t port = server.port();
  auto first = std::async(std::launch::async, [&] { return server.serve(); });
  std::optional<RspClient> next;
  {
    RspClient c(port);
    ASSERT_TRUE(c.connected());
    EXPECT_EQ(c.request("Z0,80000010,2"), "OK");
    EXPECT_EQ(c.request("Z2,80000100,4"), "OK");
    EXPECT_EQ(c.request("QStartNoAckMode"), "OK");
    c.ack_mode = false;
    EXPECT_EQ(c.request("D"), "OK");
    // The next client connects at once, while the server still waits for this one to close:
    // it waits for the next serve(), it is not refused.
    next.emplace(port);
    ASSERT_TRUE(next->connected());
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(first.wait_for(5s), std::future_status::ready);
  EXPECT_EQ(first.get(), SessionEnd::Detached);
  EXPECT_TRUE(cpu.watches.empty());
  RspClient& c2 = *next;
  bool waiting = false;
  for (int i = 0; i < 500 && !(waiting = server.client_waiting()); ++i) std::this_thread::sleep_for(10ms);
  EXPECT_TRUE(waiting);
  cpu.exit_after = 40;
  auto second = std::async(std::launch::async, [&] { return server.serve(); });
  // Ack mode again, the initial stop, and none of the first session's breakpoints.
  EXPECT_EQ(c2.request("?"), "T05thread:1;");
  EXPECT_EQ(c2.request("c"), "W00");
  ASSERT_EQ(second.wait_for(5s), std::future_status::ready);
  EXPECT_EQ(second.get(), SessionEnd::Exited);
  EXPECT_EQ(cpu.steps, 40u);
  EXPECT_FALSE(server.client_waiting());
  EXPECT_THROW(server.serve(), GdbServerError);  // exited: closed
}

TEST(GdbServer, ASecondClientIsRefusedDuringASession) {
  Session s;
  RspClient other(s.runner->port());
  ASSERT_TRUE(other.connected());  // the kernel accepts; the server then closes it
  EXPECT_EQ(s.rq("qC"), "QC1");
  EXPECT_TRUE(other.wait_closed());
  EXPECT_EQ(s.rq("p20"), le32(kMemBase));
  EXPECT_EQ(s.rq("k"), "<no reply>");
  EXPECT_EQ(s.runner->wait(), SessionEnd::Killed);
}

TEST(GdbServer, NoSessionAfterAKill) {
  FakeCpu cpu;
  GdbServer server(cpu, 0);
  server.listen();
  auto done = std::async(std::launch::async, [&] { return server.serve(); });
  RspClient c(server.port());
  ASSERT_TRUE(c.send_packet("k"));
  ASSERT_EQ(done.wait_for(5s), std::future_status::ready);
  EXPECT_EQ(done.get(), SessionEnd::Killed);
  EXPECT_THROW(server.serve(), GdbServerError);
  RspClient late(server.port());
  EXPECT_FALSE(late.connected());  // the port is closed
}

// ---- gdb-multiarch ----------------------------------------------------------------------------

#ifdef ARBORIST_GDB_MULTIARCH
// Runs gdb-multiarch in batch mode against the server (at most 20 s, then SIGKILL).
std::string run_gdb(uint16_t port, const std::vector<std::string>& commands, int* status) {
  std::string cmd = "timeout -k 2 20 env -u DEBUGINFOD_URLS " + std::string(ARBORIST_GDB_MULTIARCH) +
                    " -nx -batch -ex 'set architecture riscv:rv32' -ex 'target remote 127.0.0.1:" +
                    std::to_string(port) + "'";
  for (const std::string& c : commands) cmd += " -ex '" + c + "'";
  cmd += " 2>&1 </dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "<popen failed>";
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = ::pclose(p);
  std::fprintf(stderr, "---- gdb-multiarch output ----\n%s---- (status %d)\n", out.c_str(), *status);
  return out;
}

TEST(GdbServer, GdbMultiarchReadsStepsAndKills) {
  FakeCpu cpu;
  ServerRunner runner(cpu);
  int status = -1;
  const std::string out = run_gdb(runner.port(),
                                  {"info registers pc", "x/4xw 0x80000000", "stepi", "info registers pc", "kill"}, &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status << "\n" << out;
  EXPECT_TRUE(has_line(out, {"pc", "0x80000000", "0x80000000"})) << out;
  EXPECT_TRUE(has_line(out, {"0x80000000:", "0x00000013", "0x00100093", "0x00200113", "0x00308193"})) << out;
  EXPECT_TRUE(has_line(out, {"pc", "0x80000004", "0x80000004"})) << out;
  EXPECT_TRUE(contains(out, "killed")) << out;
  EXPECT_EQ(runner.wait(), SessionEnd::Killed) << out;
  EXPECT_TRUE(cpu.killed);
  EXPECT_EQ(cpu.steps, 1u);
}

TEST(GdbServer, GdbMultiarchBreakpointContinueAndExit) {
  FakeCpu cpu;
  cpu.exit_after = 40;
  cpu.exit_code = 3;
  ServerRunner runner(cpu);
  int status = -1;
  const std::string out = run_gdb(runner.port(),
                                  {"break *0x80000010", "continue", "info registers pc", "set var $a0 = 0x1234",
                                   "print/x $a0", "delete", "continue"},
                                  &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status << "\n" << out;
  EXPECT_TRUE(contains(out, "Breakpoint 1, 0x80000010")) << out;
  EXPECT_TRUE(has_line(out, {"pc", "0x80000010", "0x80000010"})) << out;
  EXPECT_TRUE(contains(out, "= 0x1234")) << out;
  EXPECT_TRUE(contains(out, "exited with code 03")) << out;
  EXPECT_EQ(runner.wait(), SessionEnd::Exited) << out;
  EXPECT_EQ(cpu.regs[10], 0x1234u);
  EXPECT_EQ(cpu.steps, 40u);
}

TEST(GdbServer, GdbMultiarchCsrsWatchpointAndMonitor) {
  FakeCpu cpu;
  cpu.csrs = {{0x300, 0x1880}, {0x304, 0x80}, {0x340, 0}, {0x342, 0x80000007}, {0xb00, 1000}, {0xb02, 500}};
  cpu.can_watch = true;
  cpu.accesses[0x80000010] = {true, 0x80000100, 4};
  const uint8_t before = cpu.mem[0x100];
  ServerRunner runner(cpu);
  int status = -1;
  const std::string out = run_gdb(runner.port(),
                                  {"info registers mcause", "p/x $mstatus", "p $minstret", "set $mscratch = 0x5a5a",
                                   "p/x $mscratch", "watch *(unsigned char *)0x80000100", "continue",
                                   "info registers pc", "monitor echo hi from the target", "kill"},
                                  &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status << "\n" << out;
  EXPECT_TRUE(contains(out, "mcause         0x80000007")) << out;
  EXPECT_TRUE(contains(out, "$1 = 0x1880")) << out;
  EXPECT_TRUE(contains(out, "$2 = 500")) << out;
  EXPECT_TRUE(contains(out, "$3 = 0x5a5a")) << out;
  EXPECT_EQ(cpu.csrs[0x340], 0x5a5au);
  // gdb got the stop before the store, stepped it and shows the new value after it.
  EXPECT_TRUE(contains(out, "Hardware watchpoint 1: *(unsigned char *)0x80000100")) << out;
  EXPECT_TRUE(contains(out, "Old value = " + std::to_string(before))) << out;
  EXPECT_TRUE(contains(out, "New value = " + std::to_string(before + 1))) << out;
  EXPECT_TRUE(has_line(out, {"pc", "0x80000014", "0x80000014"})) << out;
  EXPECT_TRUE(contains(out, "hi from the target\n")) << out;
  EXPECT_EQ(runner.wait(), SessionEnd::Killed) << out;
  EXPECT_EQ(cpu.mem[0x100], before + 1);
  EXPECT_TRUE(cpu.watches.empty());
}

TEST(GdbServer, GdbMultiarchDetachThenANewGdb) {
  FakeCpu cpu;
  GdbServer server(cpu, 0);
  server.listen();
  std::vector<SessionEnd> ends;
  std::thread serving([&] {
    for (;;) {
      const SessionEnd e = server.serve();
      ends.push_back(e);
      if (e != SessionEnd::Detached && e != SessionEnd::Disconnected) return;
    }
  });
  int status = -1;
  const std::string a = run_gdb(server.port(), {"stepi", "info registers pc", "detach"}, &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << a;
  EXPECT_TRUE(has_line(a, {"pc", "0x80000004", "0x80000004"})) << a;
  EXPECT_TRUE(contains(a, "[Inferior 1 (Remote target) detached]")) << a;
  const std::string b = run_gdb(server.port(), {"info registers pc", "stepi", "info registers pc", "kill"}, &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << b;
  EXPECT_TRUE(has_line(b, {"pc", "0x80000004", "0x80000004"})) << b;
  EXPECT_TRUE(has_line(b, {"pc", "0x80000008", "0x80000008"})) << b;
  serving.join();
  EXPECT_EQ(ends, (std::vector<SessionEnd>{SessionEnd::Detached, SessionEnd::Killed}));
  EXPECT_TRUE(cpu.killed);
}
#endif

}  // namespace
}  // namespace arborist::vp
