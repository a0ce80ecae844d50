#pragma once
// How much of sc_report the front end shows: `--log-level LEVEL` for every message type and
// `--log-level TYPE=LEVEL` for one module's (a message type such as arborist/vp/control, and
// the types below it, arborist/vp/control/...). Levels, from quiet to loud:
//   error    errors and fatals only
//   warning  and warnings
//   info     and infos up to SC_MEDIUM verbosity (the default)
//   debug    and infos of every verbosity (SC_DEBUG)
// Errors and fatals are always shown, with the actions they have (an error still ends the run).
#include <map>
#include <string>

namespace arborist::vp {

class LogLevels {
 public:
  enum Level { Error = 0, Warning = 1, Info = 2, Debug = 3 };

  // "debug" or "arborist/vp/control=debug"; throws InputError naming `origin` when malformed.
  void parse(const std::string& text, const std::string& origin);
  // Installs the levels as the sc_report handler and sets the kernel's verbosity so that the
  // loudest level asked for reaches the handler.
  void install() const;
  // The level of a message type: its own, the nearest enclosing type's, or the global one.
  Level level_of(const std::string& msg_type) const;

 private:
  Level global_ = Info;
  std::map<std::string, Level> per_type_;
};

}  // namespace arborist::vp
