#pragma once
// A GDB remote serial protocol server for one RV32 core (riscv:rv32: x0..x31, pc and the
// machine CSRs of csr_list()).
//
//   GdbServer server(target, 3333);   // 0 = any free port
//   server.serve();                   // blocks: listen on 127.0.0.1, one session, then returns
//
// The server keeps the software breakpoints itself (Z0/z0; no memory is patched): a continue
// stops when the pc reaches one. Watchpoints (Z2/Z3/Z4) go to the target. It answers qSupported
// (PacketSize, swbreak+, qXfer:features:read+, QStartNoAckMode+), ?, g/G, p/P (CSRs too), m/M/X,
// Z0-Z4/z0-z4, s/S, c/C, vCont?/vCont, k, vKill, D, qAttached, qC, H, T, qfThreadInfo/
// qsThreadInfo, qSymbol, qRcmd (monitor), qXfer:features:read:target.xml, Ctrl-C (0x03) while
// running, and sends S/T stop replies (watch:/rwatch:/awatch: for watchpoints) and W on exit.
// Anything else gets the empty "unsupported" reply.
//
// Sessions: after one ends with Detached or Disconnected the server keeps listening on the same
// port and serve() may be called again for the next client (client_waiting() tells, without
// blocking, that one has connected). While a session runs, further clients are refused (their
// connection is closed at once).
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>

#include "arborist/vp/debug/debug_target.hpp"

namespace arborist::vp {

// Socket errors (the message names 127.0.0.1:PORT and the cause, e.g. the port is in use).
class GdbServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GdbServer {
 public:
  enum class SessionEnd {
    None,          // serve() has not finished
    Killed,        // gdb sent k / vKill; DebugTarget::kill() was called
    Detached,      // gdb sent D: the program should run on without the debugger
    Exited,        // the program exited; gdb got W
    Disconnected,  // the client closed the connection (or stopped acknowledging)
    Shutdown,      // shutdown() was called
  };

  GdbServer(DebugTarget& target, uint16_t port);
  ~GdbServer();
  GdbServer(const GdbServer&) = delete;
  GdbServer& operator=(const GdbServer&) = delete;

  // Binds 127.0.0.1:port and listens, then prints "gdb server listening on 127.0.0.1:PORT" to
  // stderr. Idempotent; serve() calls it when it has not run. Throws GdbServerError (naming the
  // port) when the port is in use or the socket cannot be made. Call it before starting serve()
  // on another thread when the caller needs port() at once.
  void listen();

  // listen() if needed, accept one connection, run the session to its end and close the
  // connection. Blocks. After Detached or Disconnected the server still listens and serve() may
  // run again; after Killed, Exited or Shutdown it has closed its socket and a further call
  // throws GdbServerError. Each session starts afresh: ack mode, no breakpoints, no watchpoints
  // (the server removes the target's watchpoints when a session ends).
  SessionEnd serve();

  // Non-blocking: a client has connected and waits for serve() (false when not listening).
  bool client_waiting();
  // The session of serve() on a stream socket that is already connected (a socketpair end, a
  // descriptor a caller accepted): no listening, no messages on stderr. The server owns `fd` and
  // closes it. Runs once per server, like serve() (a second call, or one after serve(), throws).
  SessionEnd serve_connection(int fd);

  // The bound port once listening (the one asked for before that).
  uint16_t port() const;

  // Thread-safe and non-blocking: makes serve() return soon (SessionEnd::Shutdown), whether it
  // is waiting for a client, for a packet, or running the target.
  void shutdown();

  // How the last serve() ended (None while it runs).
  SessionEnd end_reason() const;

  // Packet trace ("<- packet", "-> reply") to `log`; nullptr turns it off. The environment
  // variable ARBORIST_GDB_TRACE=1 turns it on (to stderr) for every server.
  void set_trace(std::ostream* log);

  // How long a sent packet waits for gdb's '+' before it is sent again (three times, then the
  // session ends as Disconnected). Default 10000 ms.
  void set_ack_timeout_ms(int ms);

  // The target description sent through qXfer:features:read:target.xml: the feature
  // org.gnu.gdb.riscv.cpu (x0..x31, pc: regnum 0..32) and org.gnu.gdb.riscv.csr with the CSRs of
  // csr_list(), each as regnum kCsrRegBase + its number (gdb's numbering, as OpenOCD's).
  static const std::string& target_xml();

  static constexpr unsigned kCsrRegBase = 65;
  struct Csr {
    const char* name;
    uint16_t number;
  };
  // mstatus, misa, mie, mtvec, mscratch, mepc, mcause, mtval, mip, mcycle, minstret, mcycleh,
  // minstreth.
  static const Csr* csr_list(size_t& count);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

const char* to_string(GdbServer::SessionEnd e);

}  // namespace arborist::vp
