#pragma once
// A GDB remote serial protocol server for one RV32 core (riscv:rv32, 33 registers: x0..x31, pc).
//
//   GdbServer server(target, 3333);   // 0 = any free port
//   server.serve();                   // blocks: listen on 127.0.0.1, one session, then returns
//
// The server keeps the software breakpoints itself (Z0/z0; no memory is patched): a continue
// stops when the pc reaches one. It answers qSupported (PacketSize, swbreak+, qXfer:features:read+,
// QStartNoAckMode+), ?, g/G, p/P, m/M/X, Z0/z0 (Z1/z1 alike), s/S, c/C, vCont?/vCont, k, vKill,
// D, qAttached, qC, H, T, qfThreadInfo/qsThreadInfo, qSymbol, qXfer:features:read:target.xml,
// Ctrl-C (0x03) while running, and sends S/T stop replies and W on exit. Anything else gets the
// empty "unsupported" reply.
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

  // listen() if needed, accept one connection, run the session to its end, close everything.
  // Blocks; runs once per server (a second call throws GdbServerError).
  SessionEnd serve();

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

  // The target description sent through qXfer:features:read:target.xml.
  static const std::string& target_xml();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

const char* to_string(GdbServer::SessionEnd e);

}  // namespace arborist::vp
