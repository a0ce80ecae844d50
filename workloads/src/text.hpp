#pragma once
// Small strict text-parsing helpers shared by the file loaders (private to the library).
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace arborist {
namespace text {

// The whitespace-separated tokens of a line; a trailing '\r' (CRLF files) is whitespace too.
inline std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream ls(line);
  std::string tok;
  while (ls >> tok) out.push_back(tok);
  return out;
}

// Whole-token integer; false on junk, overflow or an empty token.
inline bool parse_long(const std::string& tok, long& out) {
  if (tok.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(tok.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

// Whole-token finite number.
inline bool parse_double(const std::string& tok, double& out) {
  if (tok.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(tok.c_str(), &end);
  return *end == '\0' && errno == 0 && std::isfinite(out);
}

// A token as a message may show it: printable ASCII only (a binary file's bytes become '?'),
// at most 32 characters.
inline std::string printable(const std::string& tok) {
  std::string out;
  for (size_t i = 0; i < tok.size() && i < 32; ++i) {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    out += (c >= 0x20 && c < 0x7F) ? static_cast<char>(c) : '?';
  }
  if (tok.size() > 32) out += "...";
  return out;
}

inline std::string line_ref(long lineno) { return "line " + std::to_string(lineno); }

}  // namespace text
}  // namespace arborist
