// The GDB remote serial protocol server: one TCP session on 127.0.0.1, all-stop mode, one thread.
//
// Input is cut into events (ack '+', nack '-', interrupt 0x03, packet) by a small framer. While
// the target runs, the should_stop callback polls the socket (without blocking, every few
// milliseconds of host time) so that a Ctrl-C or a closed connection stops it.
#include "arborist/vp/debug/gdb_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <optional>
#include <set>
#include <string_view>
#include <vector>

namespace arborist::vp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr unsigned kNumRegs = 33;          // x0..x31, pc
constexpr unsigned kPcReg = 32;
constexpr size_t kPacketSize = 0x4000;     // what qSupported announces (PacketSize=4000)
constexpr size_t kMaxPayload = kPacketSize - 16;
constexpr size_t kMaxIncoming = 1 << 20;   // longer packets are dropped (and nacked)
constexpr int kSigInt = 2, kSigTrap = 5, kSigSegv = 11;
constexpr int kPollEveryCalls = 64;        // should_stop: look at the clock every 64 calls,
constexpr auto kPollInterval = std::chrono::milliseconds(2);  // poll the socket every 2 ms
constexpr int kCloseDrainMs = 500;         // after the last reply, wait this long for gdb to close
constexpr int kSendTimeoutMs = 10000;

const char kHex[] = "0123456789abcdef";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A hex number of at most 32 bits (leading zeros allowed). False on anything else.
bool parse_hex(std::string_view s, uint32_t& out) {
  if (s.empty()) return false;
  uint64_t v = 0;
  for (char c : s) {
    const int d = hex_value(c);
    if (d < 0) return false;
    v = (v << 4) | static_cast<uint64_t>(d);
    if (v > 0xffffffffull) return false;
  }
  out = static_cast<uint32_t>(v);
  return true;
}

bool parse_hex_bytes(std::string_view s, std::vector<uint8_t>& out) {
  if (s.size() % 2) return false;
  out.resize(s.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) {
    const int hi = hex_value(s[2 * i]), lo = hex_value(s[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  return true;
}

void append_hex_byte(std::string& s, uint8_t b) {
  s += kHex[b >> 4];
  s += kHex[b & 0xf];
}

// A register as gdb wants it: target byte order (little-endian), two hex digits a byte.
void append_reg(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) append_hex_byte(s, static_cast<uint8_t>(v >> (8 * i)));
}

bool parse_reg(std::string_view s, uint32_t& v) {
  std::vector<uint8_t> b;
  if (s.size() != 8 || !parse_hex_bytes(s, b)) return false;
  v = static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 | static_cast<uint32_t>(b[2]) << 16 |
      static_cast<uint32_t>(b[3]) << 24;
  return true;
}

// "addr,len" (the rest after it, if any, goes to `rest`).
bool parse_addr_len(std::string_view s, uint32_t& addr, uint32_t& len, std::string_view* rest = nullptr) {
  const size_t comma = s.find(',');
  if (comma == std::string_view::npos) return false;
  size_t end = s.find_first_of(":;", comma + 1);
  if (end == std::string_view::npos) end = s.size();
  if (!parse_hex(s.substr(0, comma), addr) || !parse_hex(s.substr(comma + 1, end - comma - 1), len)) return false;
  if (rest) *rest = end < s.size() ? s.substr(end + 1) : std::string_view();
  else if (end != s.size()) return false;
  return true;
}

// Binary data as the protocol escapes it: '}' then the byte xor 0x20 for '#', '$', '}' and '*'.
std::string escape_binary(std::string_view data) {
  std::string out;
  out.reserve(data.size());
  for (char c : data) {
    if (c == '#' || c == '$' || c == '}' || c == '*') {
      out += '}';
      out += static_cast<char>(c ^ 0x20);
    } else {
      out += c;
    }
  }
  return out;
}

bool unescape_binary(std::string_view data, std::vector<uint8_t>& out) {
  out.clear();
  for (size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '}') {
      if (++i == data.size()) return false;
      out.push_back(static_cast<uint8_t>(data[i] ^ 0x20));
    } else {
      out.push_back(static_cast<uint8_t>(data[i]));
    }
  }
  return true;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// The machine CSRs the description lists (gdb's regnum for CSR n is kCsrRegBase + n).
constexpr GdbServer::Csr kCsrs[] = {
    {"mstatus", 0x300}, {"misa", 0x301}, {"mie", 0x304},    {"mtvec", 0x305},   {"mscratch", 0x340},
    {"mepc", 0x341},    {"mcause", 0x342}, {"mtval", 0x343}, {"mip", 0x344},     {"mcycle", 0xb00},
    {"minstret", 0xb02}, {"mcycleh", 0xb80}, {"minstreth", 0xb82}};
constexpr unsigned kCsrRegEnd = GdbServer::kCsrRegBase + 0x1000;

bool is_csr_reg(uint32_t n) { return n >= GdbServer::kCsrRegBase && n < kCsrRegEnd; }

std::string build_target_xml() {
  static const char* const kNames[kNumRegs] = {
      "zero", "ra", "sp", "gp", "tp", "t0", "t1", "t2", "fp", "s1", "a0",  "a1",  "a2", "a3", "a4", "a5", "a6",
      "a7",   "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "t3", "t4", "t5", "t6", "pc"};
  std::string x =
      "<?xml version=\"1.0\"?>\n"
      "<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n"
      "<target version=\"1.0\">\n"
      "  <architecture>riscv:rv32</architecture>\n"
      "  <feature name=\"org.gnu.gdb.riscv.cpu\">\n";
  for (unsigned i = 0; i < kNumRegs; ++i) {
    const char* type = "int";
    if (i == 1 || i == kPcReg) type = "code_ptr";
    if (i == 2 || i == 3 || i == 4 || i == 8) type = "data_ptr";
    x += "    <reg name=\"" + std::string(kNames[i]) + "\" bitsize=\"32\" type=\"" + type + "\" regnum=\"" +
         std::to_string(i) + "\"/>\n";
  }
  x += "  </feature>\n  <feature name=\"org.gnu.gdb.riscv.csr\">\n";
  for (const GdbServer::Csr& c : kCsrs) {
    x += "    <reg name=\"" + std::string(c.name) + "\" bitsize=\"32\" type=\"int\" regnum=\"" +
         std::to_string(GdbServer::kCsrRegBase + c.number) + "\" group=\"csr\"/>\n";
  }
  x += "  </feature>\n</target>\n";
  return x;
}

struct Event {
  enum Kind { Ack, Nack, Interrupt, Packet } kind;
  std::string data;
  bool checksum_ok = true;
};

// Cuts the byte stream into events. Between packets: '+', '-', 0x03; '$' starts a packet, which
// runs to '#' and two hex digits of checksum (the sum of the bytes between '$' and '#').
class Framer {
 public:
  void feed(const char* p, size_t n, std::deque<Event>& out) {
    for (size_t i = 0; i < n; ++i) {
      const char c = p[i];
      switch (state_) {
        case State::Idle:
          if (c == '+') out.push_back({Event::Ack, {}, true});
          else if (c == '-') out.push_back({Event::Nack, {}, true});
          else if (c == '\x03') out.push_back({Event::Interrupt, {}, true});
          else if (c == '$') start();
          break;  // anything else between packets is noise
        case State::Data:
          if (c == '$') {
            start();  // a new packet restarts the frame
          } else if (c == '#') {
            state_ = State::Check1;
          } else if (data_.size() >= kMaxIncoming) {
            overflow_ = true;
          } else {
            data_ += c;
            sum_ = static_cast<uint8_t>(sum_ + static_cast<uint8_t>(c));
          }
          break;
        case State::Check1:
          check_ = hex_value(c) < 0 ? -1 : hex_value(c) << 4;
          state_ = State::Check2;
          break;
        case State::Check2: {
          const bool ok = check_ >= 0 && hex_value(c) >= 0 && (check_ | hex_value(c)) == sum_ && !overflow_;
          out.push_back({Event::Packet, std::move(data_), ok});
          data_.clear();
          state_ = State::Idle;
          break;
        }
      }
    }
  }

 private:
  enum class State { Idle, Data, Check1, Check2 };
  void start() {
    state_ = State::Data;
    data_.clear();
    sum_ = 0;
    overflow_ = false;
  }
  State state_ = State::Idle;
  std::string data_;
  uint8_t sum_ = 0;
  int check_ = 0;
  bool overflow_ = false;
};

}  // namespace

const std::string& GdbServer::target_xml() {
  static const std::string xml = build_target_xml();
  return xml;
}

const GdbServer::Csr* GdbServer::csr_list(size_t& count) {
  count = std::size(kCsrs);
  return kCsrs;
}

const char* to_string(GdbServer::SessionEnd e) {
  switch (e) {
    case GdbServer::SessionEnd::None: return "none";
    case GdbServer::SessionEnd::Killed: return "killed";
    case GdbServer::SessionEnd::Detached: return "detached";
    case GdbServer::SessionEnd::Exited: return "exited";
    case GdbServer::SessionEnd::Disconnected: return "disconnected";
    case GdbServer::SessionEnd::Shutdown: return "shutdown";
  }
  return "?";
}

struct GdbServer::Impl {
  using Stop = DebugTarget::Stop;
  using StopReason = DebugTarget::StopReason;
  enum class Cause { None, Breakpoint, Interrupt, Closed, Shutdown };
  enum class Read { Data, Timeout, Closed, Shutdown };

  Impl(DebugTarget& t, uint16_t p) : target(t), requested_port(p), bound_port(p) {
    if (::pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0) {
      throw GdbServerError(std::string("gdb server: cannot create its wake-up pipe: ") + std::strerror(errno));
    }
    const char* env = std::getenv("ARBORIST_GDB_TRACE");
    if (env && *env && std::string(env) != "0") trace = &std::cerr;
  }

  ~Impl() {
    close_fd(conn);
    close_fd(listen_fd);
    close_fd(wake[0]);
    close_fd(wake[1]);
  }

  static void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }

  std::string where() const { return "127.0.0.1:" + std::to_string(bound_port.load()); }

  // ---- listening and accepting ----------------------------------------------------------

  void do_listen() {
    if (listen_fd >= 0) return;
    if (closed) throw GdbServerError("gdb server on " + where() + ": the server is closed (its last session ended)");
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      throw GdbServerError("gdb server: cannot create a socket for 127.0.0.1:" + std::to_string(requested_port) +
                           ": " + std::strerror(errno));
    }
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);  // rebind over TIME_WAIT
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(requested_port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 1) != 0) {
      const int err = errno;
      ::close(fd);
      std::string msg = "gdb server: cannot listen on 127.0.0.1:" + std::to_string(requested_port) + ": " +
                        std::strerror(err);
      if (err == EADDRINUSE) msg += " (port " + std::to_string(requested_port) + " is in use; choose another, or 0 for any free port)";
      throw GdbServerError(msg);
    }
    socklen_t len = sizeof a;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) bound_port = ntohs(a.sin_port);
    listen_fd = fd;
    std::fprintf(stderr, "gdb server listening on 127.0.0.1:%u\n", static_cast<unsigned>(bound_port.load()));
    std::fflush(stderr);
  }

  // Waits for one client (or shutdown()). False on shutdown.
  bool do_accept() {
    for (;;) {
      pollfd fds[2] = {{listen_fd, POLLIN, 0}, {wake[0], POLLIN, 0}};
      const int n = ::poll(fds, 2, -1);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw GdbServerError("gdb server on " + where() + ": poll failed: " + std::strerror(errno));
      if (shutdown_requested || (fds[1].revents & POLLIN)) return false;
      if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
        const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0) {
          if (errno == EINTR || errno == EAGAIN || errno == ECONNABORTED) continue;
          throw GdbServerError("gdb server on " + where() + ": accept failed: " + std::strerror(errno));
        }
        conn = fd;
        const int one = 1;
        ::setsockopt(conn, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        timeval tv{kSendTimeoutMs / 1000, 0};
        ::setsockopt(conn, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
        std::fprintf(stderr, "gdb server: client connected on %s\n", where().c_str());
        std::fflush(stderr);
        return true;
      }
    }
  }

  // One session at a time: a client that connects meanwhile is closed at once.
  void refuse_client() {
    const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) return;
    ::close(fd);
    std::fprintf(stderr, "gdb server: refused a second client on %s (a session is running)\n", where().c_str());
    std::fflush(stderr);
  }

  bool client_waiting() {
    if (listen_fd < 0 || conn >= 0) return false;
    pollfd fd{listen_fd, POLLIN, 0};
    return ::poll(&fd, 1, 0) > 0 && (fd.revents & POLLIN);
  }

  // A new session starts as gdb expects of a fresh connection.
  void reset_session() {
    in_session = true;
    peer_closed = false;
    ack_mode = true;
    swbreak = false;
    breakpoints.clear();
    watchpoints.clear();
    events.clear();
    framer = Framer();
    last_packet.clear();
    last_stop = "T05thread:1;";
  }

  // The target's watchpoints of the ending session go with it.
  void drop_watchpoints() {
    for (const Watch& w : watchpoints) target.remove_watchpoint(w.kind, w.addr, w.len);
    watchpoints.clear();
  }

  // ---- reading ---------------------------------------------------------------------------

  // Waits up to timeout_ms (-1 = forever) for input and feeds it to the framer.
  Read read_some(int timeout_ms) {
    if (shutdown_requested) return Read::Shutdown;
    if (peer_closed) return Read::Closed;
    const bool refusing = in_session && listen_fd >= 0;
    pollfd fds[3] = {{conn, POLLIN, 0}, {wake[0], POLLIN, 0}, {listen_fd, POLLIN, 0}};
    const int n = ::poll(fds, refusing ? 3 : 2, timeout_ms);
    if (n < 0) return errno == EINTR ? Read::Data : Read::Closed;
    if (shutdown_requested || (fds[1].revents & POLLIN)) return Read::Shutdown;
    if (n == 0) return Read::Timeout;
    if (refusing && (fds[2].revents & POLLIN)) refuse_client();
    if (fds[0].revents & POLLNVAL) {
      peer_closed = true;
      return Read::Closed;
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      char buf[4096];
      const ssize_t got = ::recv(conn, buf, sizeof buf, 0);
      if (got == 0 || (got < 0 && errno != EINTR && errno != EAGAIN)) {
        peer_closed = true;
        return Read::Closed;
      }
      if (got > 0) framer.feed(buf, static_cast<size_t>(got), events);
      return Read::Data;
    }
    return Read::Data;
  }

  // The next event, waiting up to timeout_ms (-1 = forever). Empty on timeout, close or shutdown.
  std::optional<Event> next_event(int timeout_ms) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
    for (;;) {
      if (!events.empty()) {
        Event e = std::move(events.front());
        events.pop_front();
        return e;
      }
      int wait = -1;
      if (timeout_ms >= 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return std::nullopt;
        wait = static_cast<int>(left);
      }
      const Read r = read_some(wait);
      if (r == Read::Closed || r == Read::Shutdown) return std::nullopt;
    }
  }

  // ---- writing ---------------------------------------------------------------------------

  bool send_raw(std::string_view s) {
    while (!s.empty()) {
      const ssize_t n = ::send(conn, s.data(), s.size(), MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        peer_closed = true;  // EPIPE, ECONNRESET, or SO_SNDTIMEO ran out: the client is gone
        return false;
      }
      s.remove_prefix(static_cast<size_t>(n));
    }
    return true;
  }

  // Frames and sends a reply; in ack mode waits for '+' (resending on '-' or on a timeout).
  // False when the client is gone.
  bool send_packet(const std::string& payload) {
    uint8_t sum = 0;
    for (char c : payload) sum = static_cast<uint8_t>(sum + static_cast<uint8_t>(c));
    std::string framed;
    framed.reserve(payload.size() + 4);
    framed += '$';
    framed += payload;
    framed += '#';
    append_hex_byte(framed, sum);
    last_packet = framed;
    if (trace) *trace << "gdb -> " << (payload.size() > 200 ? payload.substr(0, 200) + "..." : payload) << "\n";
    if (!send_raw(framed)) return false;
    if (!ack_mode) return true;
    int nacks = 0, timeouts = 0;
    for (;;) {
      std::optional<Event> e = next_event(ack_timeout_ms);
      if (!e) {
        if (peer_closed || shutdown_requested) return false;
        if (++timeouts > 3) {
          if (trace) *trace << "gdb: no ack, giving up\n";
          peer_closed = true;
          return false;
        }
        if (!send_raw(framed)) return false;
        continue;
      }
      switch (e->kind) {
        case Event::Ack: return true;
        case Event::Nack:
          if (++nacks > 16) {
            peer_closed = true;
            return false;
          }
          if (!send_raw(framed)) return false;
          break;
        case Event::Interrupt: break;  // nothing runs now
        case Event::Packet:            // a new request: gdb took the reply
          events.push_front(std::move(*e));
          return true;
      }
    }
  }

  // Ends the connection politely: no more output, let gdb read the rest and close its end. A
  // client that connects meanwhile (gdb again, at once after its detach) waits for serve().
  void close_connection() {
    in_session = false;
    if (conn < 0) return;
    ::shutdown(conn, SHUT_WR);
    const auto deadline = Clock::now() + std::chrono::milliseconds(kCloseDrainMs);
    while (!peer_closed && !shutdown_requested) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) break;
      const Read r = read_some(static_cast<int>(left));
      if (r != Read::Data) break;
      events.clear();
    }
    close_fd(conn);
  }

  // ---- the session -----------------------------------------------------------------------

  SessionEnd run_session() {
    for (;;) {
      std::optional<Event> e = next_event(-1);
      if (!e) return shutdown_requested ? SessionEnd::Shutdown : SessionEnd::Disconnected;
      switch (e->kind) {
        case Event::Ack: break;
        case Event::Nack:  // gdb lost our last reply
          if (ack_mode && !last_packet.empty()) send_raw(last_packet);
          break;
        case Event::Interrupt: break;  // already stopped: the stop reply went out
        case Event::Packet:
          if (!e->checksum_ok) {
            if (trace) *trace << "gdb <- (bad checksum) " << e->data << "\n";
            if (ack_mode) send_raw("-");
            break;
          }
          if (trace) *trace << "gdb <- " << (e->data.size() > 200 ? e->data.substr(0, 200) + "..." : e->data) << "\n";
          if (ack_mode && !send_raw("+")) return SessionEnd::Disconnected;
          if (std::optional<SessionEnd> end = handle(e->data)) return *end;
      }
      if (shutdown_requested) return SessionEnd::Shutdown;
      if (peer_closed) return SessionEnd::Disconnected;
    }
  }

  // One request. A value ends the session.
  std::optional<SessionEnd> handle(const std::string& pkt) {
    const std::string_view p(pkt);
    const std::string_view args = p.empty() ? p : p.substr(1);
    switch (p.empty() ? '\0' : p[0]) {
      case '?': reply(last_stop); return {};
      case 'g': {
        std::string s;
        for (unsigned i = 0; i < kNumRegs; ++i) append_reg(s, i == 0 ? 0 : target.read_reg(i));
        reply(s);
        return {};
      }
      case 'G': {
        if (args.size() % 8 || args.size() > 8 * kNumRegs) return reply_error(1);
        std::vector<uint32_t> v(args.size() / 8);
        for (size_t i = 0; i < v.size(); ++i)
          if (!parse_reg(args.substr(8 * i, 8), v[i])) return reply_error(1);
        for (size_t i = 0; i < v.size(); ++i) if (i != 0) target.write_reg(static_cast<unsigned>(i), v[i]);
        reply("OK");
        return {};
      }
      case 'p': {
        uint32_t n;
        if (!parse_hex(args, n) || !(n < kNumRegs || is_csr_reg(n))) return reply_error(1);
        std::string s;
        if (n < kNumRegs) {
          append_reg(s, n == 0 ? 0 : target.read_reg(n));
        } else {
          uint32_t v;
          if (target.read_csr(static_cast<uint16_t>(n - GdbServer::kCsrRegBase), v)) append_reg(s, v);
          else s = "xxxxxxxx";  // gdb shows it as <unavailable>
        }
        reply(s);
        return {};
      }
      case 'P': {
        const size_t eq = args.find('=');
        uint32_t n, v;
        if (eq == std::string_view::npos || !parse_hex(args.substr(0, eq), n) || !(n < kNumRegs || is_csr_reg(n)) ||
            !parse_reg(args.substr(eq + 1), v))
          return reply_error(1);
        if (n >= kNumRegs) {
          if (!target.write_csr(static_cast<uint16_t>(n - GdbServer::kCsrRegBase), v)) return reply_error(1);
        } else if (n != 0) {
          target.write_reg(n, v);
        }
        reply("OK");
        return {};
      }
      case 'm': {
        uint32_t addr, len;
        if (!parse_addr_len(args, addr, len)) return reply_error(1);
        len = static_cast<uint32_t>(std::min<uint64_t>({len, kMaxPayload / 2, (uint64_t{1} << 32) - addr}));
        std::vector<uint8_t> buf(len);
        size_t got = len;
        if (len > 0 && !target.read_mem(addr, buf.data(), len)) {
          got = 0;  // give gdb the readable prefix
          while (got < len && target.read_mem(addr + static_cast<uint32_t>(got), &buf[got], 1)) ++got;
          if (got == 0) return reply_error(0x0e);  // EFAULT
        }
        std::string s;
        s.reserve(2 * got);
        for (size_t i = 0; i < got; ++i) append_hex_byte(s, buf[i]);
        reply(s);
        return {};
      }
      case 'M': {
        uint32_t addr, len;
        std::string_view rest;
        std::vector<uint8_t> bytes;
        if (!parse_addr_len(args, addr, len, &rest) || !parse_hex_bytes(rest, bytes) || bytes.size() != len)
          return reply_error(1);
        if (len > 0 && !target.write_mem(addr, bytes.data(), len)) return reply_error(0x0e);
        reply("OK");
        return {};
      }
      case 'X': {
        uint32_t addr, len;
        std::string_view rest;
        std::vector<uint8_t> bytes;
        if (!parse_addr_len(args, addr, len, &rest) || !unescape_binary(rest, bytes) || bytes.size() != len)
          return reply_error(1);
        if (len > 0 && !target.write_mem(addr, bytes.data(), len)) return reply_error(0x0e);
        reply("OK");
        return {};
      }
      case 'Z':
      case 'z': {
        // Ztype,addr,kind[;cond...]: Z0/Z1 software and hardware breakpoints, both kept here;
        // Z2/Z3/Z4 write, read and access watchpoints of `kind` bytes, kept by the target.
        if (args.size() < 2 || args[1] != ',') return reply_error(1);
        if (args[0] < '0' || args[0] > '4') {
          reply("");  // no such type
          return {};
        }
        std::string_view rest = args.substr(2);
        const size_t semi = rest.find(';');
        if (semi != std::string_view::npos) rest = rest.substr(0, semi);
        uint32_t addr, kind;
        if (!parse_addr_len(rest, addr, kind)) return reply_error(1);
        const bool insert = p[0] == 'Z';
        if (args[0] == '0' || args[0] == '1') {
          if (insert) breakpoints.insert(addr);
          else breakpoints.erase(addr);
          reply("OK");
          return {};
        }
        using WatchKind = DebugTarget::WatchKind;
        const WatchKind wk = args[0] == '2' ? WatchKind::Write : args[0] == '3' ? WatchKind::Read : WatchKind::Access;
        if (kind == 0 || uint64_t{addr} + kind > (uint64_t{1} << 32)) return reply_error(0x16);  // EINVAL
        const Watch w{wk, addr, kind};
        if (insert) {
          if (watchpoints.count(w)) {
            reply("OK");
          } else if (target.add_watchpoint(wk, addr, kind)) {
            watchpoints.insert(w);
            reply("OK");
          } else {
            reply("");  // the target cannot watch: "unsupported"
          }
        } else {
          if (watchpoints.erase(w)) target.remove_watchpoint(wk, addr, kind);
          reply("OK");
        }
        return {};
      }
      case 's':
      case 'c': {
        uint32_t addr;
        if (!args.empty()) {
          if (!parse_hex(args, addr)) return reply_error(1);
          target.write_reg(kPcReg, addr);
        }
        return run(p[0] == 's');
      }
      case 'S':
      case 'C': {  // Csig[;addr]: the signal is not delivered (there is no OS to take it)
        const size_t semi = args.find(';');
        uint32_t addr;
        if (semi != std::string_view::npos) {
          if (!parse_hex(args.substr(semi + 1), addr)) return reply_error(1);
          target.write_reg(kPcReg, addr);
        }
        return run(p[0] == 'S');
      }
      case 'k':  // no reply: gdb does not wait for one
        target.kill();
        return SessionEnd::Killed;
      case 'D':
        reply("OK");
        return SessionEnd::Detached;
      case 'H': reply("OK"); return {};  // Hg/Hc: there is one thread
      case 'T': reply("OK"); return {};  // thread alive
      case 'v': return handle_v(p);
      case 'q': handle_q(p); return {};
      case 'Q':
        if (p == "QStartNoAckMode") {
          reply("OK");  // acknowledged in ack mode; no acks after this
          ack_mode = false;
        } else {
          reply("");
        }
        return {};
      default: reply(""); return {};
    }
  }

  std::optional<SessionEnd> handle_v(std::string_view p) {
    if (p == "vCont?") {
      reply("vCont;c;C;s;S");
      return {};
    }
    if (starts_with(p, "vCont;")) {
      // vCont;action[:thread][;action[:thread]]...: the first action for our (only) thread,
      // or the first default action, applies.
      std::string_view rest = p.substr(6);
      std::optional<char> chosen, fallback;
      while (!rest.empty()) {
        const size_t semi = rest.find(';');
        std::string_view item = rest.substr(0, semi);
        rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
        const size_t colon = item.find(':');
        const std::string_view thread = colon == std::string_view::npos ? std::string_view() : item.substr(colon + 1);
        if (item.empty()) continue;
        const char a = item[0];
        if (a != 'c' && a != 'C' && a != 's' && a != 'S') {
          reply_error(1);
          return {};
        }
        if (!fallback) fallback = a;
        if (thread.empty() || thread == "-1" || thread == "1" || thread == "p1.1" || thread == "p1.-1" ||
            thread == "p-1.-1") {
          chosen = a;
          break;
        }
      }
      if (!chosen) chosen = fallback;
      if (!chosen) {
        reply_error(1);
        return {};
      }
      return run(*chosen == 's' || *chosen == 'S');
    }
    if (starts_with(p, "vKill")) {
      target.kill();
      reply("OK");
      return SessionEnd::Killed;
    }
    reply("");  // vMustReplyEmpty, vFile, vRun, ...: unsupported
    return {};
  }

  void handle_q(std::string_view p) {
    if (starts_with(p, "qSupported")) {
      swbreak = p.find("swbreak+") != std::string_view::npos;
      reply("PacketSize=4000;qXfer:features:read+;swbreak+;QStartNoAckMode+;vContSupported+");
    } else if (p == "qAttached" || starts_with(p, "qAttached:")) {
      reply("1");  // an existing program: quitting gdb detaches instead of killing
    } else if (p == "qC") {
      reply("QC1");
    } else if (p == "qfThreadInfo") {
      reply("m1");
    } else if (p == "qsThreadInfo") {
      reply("l");
    } else if (starts_with(p, "qSymbol")) {
      reply("OK");
    } else if (starts_with(p, "qRcmd,")) {
      std::vector<uint8_t> bytes;
      if (!parse_hex_bytes(p.substr(6), bytes)) {
        reply("E01");
        return;
      }
      std::string cmd(bytes.begin(), bytes.end());
      const size_t b = cmd.find_first_not_of(" \t"), e = cmd.find_last_not_of(" \t\r\n");
      cmd = b == std::string::npos ? std::string() : cmd.substr(b, e - b + 1);
      std::string out;
      if (!target.monitor(cmd, out)) {
        out = cmd.empty() ? "monitor: no command given (`monitor help` lists them)\n"
                          : "monitor: unknown command '" + cmd + "' (`monitor help` lists the commands)\n";
      }
      // The text as console output packets ('O' + hex), then the final OK.
      constexpr size_t kChunk = kMaxPayload / 2 - 8;
      for (size_t off = 0; off < out.size(); off += kChunk) {
        std::string o = "O";
        const size_t n = std::min(kChunk, out.size() - off);
        o.reserve(1 + 2 * n);
        for (size_t i = 0; i < n; ++i) append_hex_byte(o, static_cast<uint8_t>(out[off + i]));
        if (!send_packet(o)) return;
      }
      reply("OK");
    } else if (starts_with(p, "qXfer:features:read:")) {
      std::string_view rest = p.substr(std::string_view("qXfer:features:read:").size());
      const size_t colon = rest.rfind(':');
      uint32_t off, len;
      if (colon == std::string_view::npos || !parse_addr_len(rest.substr(colon + 1), off, len)) {
        reply("E01");
      } else if (rest.substr(0, colon) != "target.xml") {
        reply("E00");  // no such annex
      } else {
        const std::string& xml = target_xml();
        if (off > xml.size()) {
          reply("E01");
        } else {
          // Escaping can double a byte: take at most half the payload room.
          const size_t n = std::min<size_t>({len, xml.size() - off, kMaxPayload / 2});
          const bool last = off + n >= xml.size();
          reply((last ? "l" : "m") + escape_binary(std::string_view(xml).substr(off, n)));
        }
      }
    } else {
      reply("");  // qOffsets, qTStatus, ...: unsupported
    }
  }

  void reply(const std::string& s) { send_packet(s); }

  std::optional<SessionEnd> reply_error(int code) {
    std::string s = "E";
    append_hex_byte(s, static_cast<uint8_t>(code));
    send_packet(s);
    return {};
  }

  std::string stop_reply(int sig, bool at_breakpoint, const Stop* watch = nullptr) {
    std::string s = "T";
    append_hex_byte(s, static_cast<uint8_t>(sig));
    if (at_breakpoint && swbreak) s += "swbreak:;";
    if (watch) {
      using WatchKind = DebugTarget::WatchKind;
      const WatchKind k = watch->watch_kind;
      s += k == WatchKind::Write ? "watch:" : k == WatchKind::Read ? "rwatch:" : "awatch:";
      char a[16];
      std::snprintf(a, sizeof a, "%x;", static_cast<unsigned>(watch->watch_addr));
      s += a;
    }
    s += "thread:1;";
    append_hex_byte(s, kPcReg);
    s += ':';
    append_reg(s, target.read_reg(kPcReg));
    s += ';';
    return s;
  }

  // ---- running ---------------------------------------------------------------------------

  // While the target runs: take what gdb sent without waiting; Ctrl-C, a closed connection and
  // shutdown() stop the target.
  Cause poll_while_running() {
    for (int i = 0; i < 64; ++i) {  // bounded: a flooding client cannot stall the target
      const Read r = read_some(0);
      if (r == Read::Shutdown) return Cause::Shutdown;
      if (r == Read::Closed) return Cause::Closed;
      if (r == Read::Timeout) break;
    }
    bool interrupt = false;
    for (auto it = events.begin(); it != events.end();) {
      if (it->kind == Event::Interrupt) {
        interrupt = true;
        it = events.erase(it);
      } else {
        ++it;
      }
    }
    return interrupt ? Cause::Interrupt : Cause::None;
  }

  std::optional<SessionEnd> run(bool single_step) {
    Cause cause = Cause::None;
    Stop stop{StopReason::Step, 0};
    const uint32_t start_pc = target.read_reg(kPcReg);
    if (single_step) {
      stop = target.step();
    } else if (breakpoints.count(start_pc)) {
      // Resuming from a breakpoint: execute its instruction first, or we would stop at once.
      stop = target.step();
      if (stop.reason == StopReason::Step && breakpoints.count(target.read_reg(kPcReg))) {
        stop.reason = StopReason::Breakpoint;
        cause = Cause::Breakpoint;
      }
    }
    if (!single_step && stop.reason == StopReason::Step) {
      int calls = 0;
      auto last_poll = Clock::now();
      bool stopping = false;
      stop = target.resume([&](uint32_t pc) {
        if (stopping) return true;
        if (breakpoints.count(pc)) {
          cause = Cause::Breakpoint;
          return stopping = true;
        }
        if (++calls >= kPollEveryCalls) {
          calls = 0;
          const auto now = Clock::now();
          if (now - last_poll >= kPollInterval) {
            last_poll = now;
            const Cause c = poll_while_running();
            if (c != Cause::None) {
              cause = c;
              return stopping = true;
            }
          }
        }
        return false;
      });
    }
    if (cause == Cause::Shutdown || shutdown_requested) return SessionEnd::Shutdown;
    if (cause == Cause::Closed || peer_closed) return SessionEnd::Disconnected;
    switch (stop.reason) {
      case StopReason::Exited: {
        std::string s = "W";
        append_hex_byte(s, static_cast<uint8_t>(stop.exit_code & 0xff));
        last_stop = s;
        reply(s);
        return SessionEnd::Exited;
      }
      case StopReason::Fault: last_stop = stop_reply(kSigSegv, false); break;
      case StopReason::Interrupted: last_stop = stop_reply(kSigInt, false); break;
      case StopReason::Watchpoint: last_stop = stop_reply(kSigTrap, false, &stop); break;
      case StopReason::Step:
      case StopReason::Breakpoint:
        if (cause == Cause::Interrupt) {
          last_stop = stop_reply(kSigInt, false);
        } else {
          // swbreak only for our own breakpoints; an ebreak in the program is a plain SIGTRAP.
          const bool ours = cause == Cause::Breakpoint ||
                            (stop.reason == StopReason::Breakpoint && breakpoints.count(target.read_reg(kPcReg)));
          last_stop = stop_reply(kSigTrap, ours && !single_step);
        }
        break;
    }
    reply(last_stop);
    if (peer_closed) return SessionEnd::Disconnected;
    return {};
  }

  DebugTarget& target;
  const uint16_t requested_port;
  std::atomic<uint16_t> bound_port;
  std::atomic<bool> shutdown_requested{false};
  std::atomic<int> end{static_cast<int>(SessionEnd::None)};
  int listen_fd = -1;
  int conn = -1;
  int wake[2] = {-1, -1};
  bool closed = false;   // after Killed, Exited, Shutdown or an error: no more sessions
  bool serving = false;  // serve() runs
  bool in_session = false;  // from the accept to the end of the session: other clients are refused
  bool peer_closed = false;
  bool ack_mode = true;
  bool swbreak = false;
  int ack_timeout_ms = 10000;
  std::ostream* trace = nullptr;
  std::set<uint32_t> breakpoints;
  struct Watch {
    DebugTarget::WatchKind kind;
    uint32_t addr, len;
    bool operator<(const Watch& o) const {
      if (kind != o.kind) return kind < o.kind;
      if (addr != o.addr) return addr < o.addr;
      return len < o.len;
    }
  };
  std::set<Watch> watchpoints;  // what the target holds for this session
  std::deque<Event> events;
  Framer framer;
  std::string last_packet;
  std::string last_stop = "T05thread:1;";
};

GdbServer::GdbServer(DebugTarget& target, uint16_t port) : impl_(std::make_unique<Impl>(target, port)) {}

GdbServer::~GdbServer() = default;

void GdbServer::listen() { impl_->do_listen(); }

GdbServer::SessionEnd GdbServer::serve() {
  Impl& m = *impl_;
  if (m.closed) throw GdbServerError("gdb server on " + m.where() + ": the server is closed (its last session ended)");
  if (m.serving) throw GdbServerError("gdb server on " + m.where() + ": serve() is already running");
  m.do_listen();
  m.serving = true;
  m.end = static_cast<int>(SessionEnd::None);
  SessionEnd end = SessionEnd::Shutdown;
  try {
    if (m.do_accept()) {
      m.reset_session();
      end = m.run_session();
      m.drop_watchpoints();
      m.close_connection();
    }
  } catch (...) {
    m.in_session = false;
    Impl::close_fd(m.conn);
    Impl::close_fd(m.listen_fd);
    m.closed = true;
    m.serving = false;
    m.end = static_cast<int>(SessionEnd::Disconnected);
    throw;
  }
  // After a detach or a lost connection the program runs on and another gdb may attach.
  const bool again = end == SessionEnd::Detached || end == SessionEnd::Disconnected;
  if (!again || m.shutdown_requested) {
    Impl::close_fd(m.listen_fd);
    m.closed = true;
  }
  m.serving = false;
  m.end = static_cast<int>(end);
  std::fprintf(stderr, "gdb server: session on %s ended (%s)%s\n", m.where().c_str(), to_string(end),
               m.closed ? "" : "; still listening");
  std::fflush(stderr);
  return end;
}

bool GdbServer::client_waiting() { return impl_->client_waiting(); }

GdbServer::SessionEnd GdbServer::serve_connection(int fd) {
  Impl& m = *impl_;
  if (m.closed || m.serving || m.listen_fd >= 0) {
    ::close(fd);
    throw GdbServerError("gdb server: serve_connection() runs once, instead of serve()");
  }
  m.serving = true;
  m.conn = fd;
  m.end = static_cast<int>(SessionEnd::None);
  SessionEnd end = SessionEnd::Shutdown;
  try {
    m.reset_session();
    end = m.run_session();
    m.drop_watchpoints();
    m.close_connection();
  } catch (...) {
    m.in_session = false;
    Impl::close_fd(m.conn);
    m.closed = true;
    m.serving = false;
    m.end = static_cast<int>(SessionEnd::Disconnected);
    throw;
  }
  m.closed = true;
  m.serving = false;
  m.end = static_cast<int>(end);
  return end;
}

uint16_t GdbServer::port() const { return impl_->bound_port; }

void GdbServer::shutdown() {
  impl_->shutdown_requested = true;
  const char b = 1;
  const ssize_t n = ::write(impl_->wake[1], &b, 1);  // wakes a poll(); a full pipe is awake already
  (void)n;
}

GdbServer::SessionEnd GdbServer::end_reason() const { return static_cast<SessionEnd>(impl_->end.load()); }

void GdbServer::set_trace(std::ostream* log) { impl_->trace = log; }

void GdbServer::set_ack_timeout_ms(int ms) { impl_->ack_timeout_ms = ms > 0 ? ms : 1; }

}  // namespace arborist::vp
