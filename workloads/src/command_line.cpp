#include "arborist/workloads/command_line.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <boost/program_options/errors.hpp>

#include "arborist/workloads/error.hpp"

namespace arborist::cli {

namespace {

// Boost's error, as InputError naming the option.
[[noreturn]] void rethrow(const po::error_with_option_name& e) {
  std::string problem = e.what();
  if (const auto* s = dynamic_cast<const po::invalid_command_line_syntax*>(&e)) {
    using K = po::invalid_command_line_syntax;
    if (s->kind() == K::missing_parameter || s->kind() == K::empty_adjacent_parameter) problem = "needs a value";
    else if (s->kind() == K::extra_parameter) problem = "takes no value";
  } else if (dynamic_cast<const po::multiple_occurrences*>(&e)) {
    problem = "given more than once (it takes one value)";
  }
  const std::string name = e.get_option_name();
  throw InputError(name.empty() ? std::string("the command line") : name, problem);
}

}  // namespace

po::parsed_options parse(const std::vector<std::string>& args, const po::options_description& desc,
                         const std::string& hint) {
  namespace st = po::command_line_style;
  // Unix style without guessing: --work is not --workload.
  const int style = st::unix_style & ~st::allow_guessing;
  try {
    po::parsed_options parsed = po::command_line_parser(args).options(desc).style(style).allow_unregistered().run();
    for (const po::option& o : parsed.options)
      if (o.unregistered || o.string_key.empty()) {
        const std::string word = o.original_tokens.empty() ? o.string_key : o.original_tokens.front();
        throw InputError(word, "unknown option" + hint);
      }
    return parsed;
  } catch (const po::error_with_option_name& e) {
    rethrow(e);
  } catch (const po::error& e) {
    throw InputError("the command line", e.what());
  }
}

po::variables_map store(const po::parsed_options& parsed) {
  po::variables_map vm;
  try {
    po::store(parsed, vm);
    po::notify(vm);
  } catch (const po::error_with_option_name& e) {
    rethrow(e);
  } catch (const po::error& e) {
    throw InputError("the command line", e.what());
  }
  return vm;
}

std::vector<std::pair<std::string, std::string>> in_order(const po::parsed_options& parsed,
                                                           const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const po::option& o : parsed.options)
    for (const std::string& n : names)
      if (o.string_key == n)
        for (const std::string& v : o.value) out.emplace_back(n, v);
  return out;
}

bool asks_for_help(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

std::string exit_codes_text(const std::vector<ExitCode>& codes) {
  std::string out = "exit codes:\n";
  for (const ExitCode& c : codes) {
    char code[16];
    std::snprintf(code, sizeof code, "  %d  ", c.code);
    out += code + c.meaning + "\n";
  }
  return out;
}

std::string help_text(const std::string& usage, const po::options_description& desc,
                      const std::vector<ExitCode>& codes) {
  std::ostringstream os;
  os << usage << "\n" << desc << "\n" << exit_codes_text(codes);
  return os.str();
}

bool given(const po::variables_map& vm, const std::string& name) {
  const auto it = vm.find(name);
  return it != vm.end() && !it->second.defaulted();
}

std::string text(const po::variables_map& vm, const std::string& name) {
  const auto it = vm.find(name);
  return it == vm.end() ? std::string() : it->second.as<std::string>();
}

std::string flag(const po::variables_map& vm, const std::string& name) { return "--" + name + " " + text(vm, name); }

long long to_int(const std::string& flag, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') throw InputError(flag + " " + text, "not an integer");
  if (v < lo || v > hi)
    throw InputError(flag + " " + text, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double to_real(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(flag + " " + text, "not a finite number");
  return v;
}

}  // namespace arborist::cli
