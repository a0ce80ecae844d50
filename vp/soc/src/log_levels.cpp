#include "arborist/vp/soc/log_levels.hpp"

#include <systemc>

#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace {

LogLevels g_levels;  // what the installed handler filters by

LogLevels::Level parse_level(const std::string& s, const std::string& origin) {
  if (s == "error") return LogLevels::Error;
  if (s == "warning") return LogLevels::Warning;
  if (s == "info") return LogLevels::Info;
  if (s == "debug") return LogLevels::Debug;
  throw InputError(origin, "unknown level '" + s + "' (expected error, warning, info or debug)");
}

void handler(const sc_core::sc_report& rep, const sc_core::sc_actions& actions) {
  const LogLevels::Level level = g_levels.level_of(rep.get_msg_type());
  const sc_core::sc_severity sev = rep.get_severity();
  if (sev == sc_core::SC_WARNING && level < LogLevels::Warning) return;
  if (sev == sc_core::SC_INFO) {
    const LogLevels::Level needed = rep.get_verbosity() > sc_core::SC_MEDIUM ? LogLevels::Debug : LogLevels::Info;
    if (level < needed) return;
  }
  sc_core::sc_report_handler::default_handler(rep, actions);
}

}  // namespace

void LogLevels::parse(const std::string& text, const std::string& origin) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    global_ = parse_level(text, origin);
    return;
  }
  const std::string type = text.substr(0, eq);
  if (type.empty()) throw InputError(origin, "expected LEVEL or MESSAGE_TYPE=LEVEL (e.g. arborist/vp/control=debug)");
  per_type_[type] = parse_level(text.substr(eq + 1), origin);
}

LogLevels::Level LogLevels::level_of(const std::string& msg_type) const {
  std::string t = msg_type;
  for (;;) {
    const auto it = per_type_.find(t);
    if (it != per_type_.end()) return it->second;
    const auto slash = t.rfind('/');
    if (slash == std::string::npos || slash == 0) return global_;
    t.resize(slash);
  }
}

void LogLevels::install() const {
  g_levels = *this;
  Level loudest = global_;
  for (const auto& [type, level] : per_type_) loudest = std::max(loudest, level);
  sc_core::sc_report_handler::set_verbosity_level(loudest == Debug ? sc_core::SC_DEBUG : sc_core::SC_MEDIUM);
  sc_core::sc_report_handler::set_handler(handler);
}

}  // namespace arborist::vp
