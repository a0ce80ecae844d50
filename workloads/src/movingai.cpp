#include "arborist/workloads/movingai.hpp"

#include <fstream>
#include <sstream>

#include "arborist/workloads/error.hpp"
#include "input_file.hpp"
#include "text.hpp"

namespace arborist {

namespace {
using text::line_ref;

// "KEY N" on line `lineno`: exactly two tokens, N a whole positive integer of at most
// kMaxGridSide.
int header_value(std::istream& in, const std::string& path, long lineno, const std::string& key) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "truncated header: missing '" + key + "'");
  const auto toks = text::tokens(line);
  long v = -1;
  if (toks.size() != 2 || toks[0] != key || !text::parse_long(toks[1], v))
    throw InputError(path, "malformed header, " + line_ref(lineno) + ": expected '" + key +
                               " N' (N a whole number), got '" + text::printable(line) + "'");
  if (v <= 0 || v > kMaxGridSide)
    throw InputError(path, line_ref(lineno) + ": implausible " + key + " " + std::to_string(v) + " (1 to " +
                               std::to_string(kMaxGridSide) + ")");
  return static_cast<int>(v);
}
}  // namespace

GridMap load_movingai_map(const std::string& path) {
  std::ifstream in = input::open(path, "a map file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("type", 0) != 0)
    throw InputError(path, "not a Moving AI map: the first line must be 'type octile'");
  const int h = header_value(in, path, 2, "height");
  const int w = header_value(in, path, 3, "width");
  if (!std::getline(in, line) || text::tokens(line) != std::vector<std::string>{"map"})
    throw InputError(path, "malformed header, line 4: expected 'map'");
  const long long cells = static_cast<long long>(w) * h;
  if (cells > kMaxGridCells)
    throw InputError(path, "the header announces " + std::to_string(w) + " x " + std::to_string(h) + " = " +
                               std::to_string(cells) + " cells, more than the limit of " +
                               std::to_string(kMaxGridCells));
  // The rows first (as much memory as the file), the grid once they are all there.
  std::vector<std::string> rows;
  for (int y = 0; y < h; ++y) {
    if (!std::getline(in, line))
      throw InputError(path, "truncated: " + std::to_string(h) + " rows announced, " + std::to_string(y) + " found");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const long lineno = 5 + y;
    if (static_cast<int>(line.size()) != w)
      throw InputError(path, line_ref(lineno) + ": row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                                 " cells, width is " + std::to_string(w));
    for (int x = 0; x < w; ++x) {
      const char c = line[x];
      if (c != '.' && c != 'G' && c != 'S' && c != '@' && c != 'O' && c != 'T' && c != 'W')
        throw InputError(path, line_ref(lineno) + ": row " + std::to_string(y) + " column " + std::to_string(x) +
                                   ": unknown cell '" + text::printable(std::string(1, c)) + "'");
    }
    rows.push_back(line);
  }
  for (long lineno = 5 + h; std::getline(in, line); ++lineno)
    if (!text::tokens(line).empty())
      throw InputError(path, line_ref(lineno) + ": unexpected data after the " + std::to_string(h) + " announced rows");
  GridMap m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[y][x];
      m.set(x, y, c == '@' || c == 'O' || c == 'T' || c == 'W');
    }
  return m;
}

std::vector<Scenario> load_movingai_scen(const std::string& path) {
  std::ifstream in = input::open(path, "a scenario file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("version", 0) != 0) throw InputError(path, "not a Moving AI scenario file: missing 'version'");
  std::vector<Scenario> out;
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    const auto toks = text::tokens(line);
    if (toks.empty()) continue;
    // bucket map width height start_x start_y goal_x goal_y optimal_length
    long v[8];
    bool ok = toks.size() == 9;
    for (int i = 0; ok && i < 8; ++i)
      ok = i == 1 || (text::parse_long(toks[i], v[i]) && v[i] >= 0 && v[i] <= kMaxGridSide);
    Scenario s;
    ok = ok && text::parse_double(toks[8], s.optimal_length);
    if (!ok)
      throw InputError(path, line_ref(lineno) + " is malformed: expected 'bucket map width height start_x start_y "
                                                "goal_x goal_y length' (whole numbers but the map and the length)");
    s.bucket = static_cast<int>(v[0]);
    s.start_x = static_cast<int>(v[4]);
    s.start_y = static_cast<int>(v[5]);
    s.goal_x = static_cast<int>(v[6]);
    s.goal_y = static_cast<int>(v[7]);
    s.line = lineno;
    out.push_back(s);
  }
  if (out.empty()) throw InputError(path, "no scenarios");
  return out;
}

}  // namespace arborist
