#pragma once
// The front ends' command lines (`arborist`, `arborist-vp`) on Boost.Program_options: one table
// per subcommand is both the parser and its --help. Boost's errors become InputError naming the
// option, so a bad command line is bad input (exit 2) with a message like every other input's.
#include <string>
#include <utility>
#include <vector>

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/parsers.hpp>
#include <boost/program_options/variables_map.hpp>

namespace arborist::cli {

namespace po = boost::program_options;

// One exit code of a tool and what it means, as --help lists it.
struct ExitCode {
  int code;
  std::string meaning;
};

// The width --help is formatted to.
constexpr unsigned kHelpWidth = 100;

// Parses `args` (the words after the subcommand) against `desc`: long options exactly as
// declared (no abbreviations; --name=value or --name value), no positional words. An unknown
// option or a stray word is InputError(word, "unknown option" + hint); a missing value, a value
// given to a switch, or a single-valued option given twice is InputError naming the option.
// The result points at `desc`, which must outlive it.
po::parsed_options parse(const std::vector<std::string>& args, const po::options_description& desc,
                         const std::string& hint);
// The parsed values by name (boost's store and notify, its errors converted as parse's are).
po::variables_map store(const po::parsed_options& parsed);

// The values of the options named in `names`, in command-line order, as (name, value) pairs:
// repeated options that apply in the order given (--set and --config interleaved).
std::vector<std::pair<std::string, std::string>> in_order(const po::parsed_options& parsed,
                                                           const std::vector<std::string>& names);

// True when one of `args` asks for help (--help or -h): help answers before anything is checked.
bool asks_for_help(const std::vector<std::string>& args);

// A subcommand's --help: `usage`, the table (boost's layout, defaults shown as (=VALUE)), then
// the exit codes.
std::string help_text(const std::string& usage, const po::options_description& desc,
                      const std::vector<ExitCode>& codes);
std::string exit_codes_text(const std::vector<ExitCode>& codes);

// True when option `name` was given on the command line (not only its default).
bool given(const po::variables_map& vm, const std::string& name);
// The string value of `name` (its default when not given; empty when it has neither).
std::string text(const po::variables_map& vm, const std::string& name);
// "--NAME VALUE", as a message names a flag and its value.
std::string flag(const po::variables_map& vm, const std::string& name);

// Numbers in flags: InputError naming "FLAG TEXT" when TEXT is not one or is out of range.
long long to_int(const std::string& flag, const std::string& text, long long lo, long long hi);
double to_real(const std::string& flag, const std::string& text);

}  // namespace arborist::cli
