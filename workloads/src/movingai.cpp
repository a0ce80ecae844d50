#include "arborist/workloads/movingai.hpp"

#include <fstream>
#include <sstream>

#include "arborist/workloads/error.hpp"

namespace arborist {

namespace {
std::ifstream open_or_throw(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the file");
  return in;
}

int header_value(std::istream& in, const std::string& path, const std::string& key) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "truncated header: missing '" + key + "'");
  std::istringstream ls(line);
  std::string k;
  long v = -1;
  if (!(ls >> k >> v) || k != key) throw InputError(path, "malformed header: expected '" + key + " N', got '" + line + "'");
  if (v <= 0 || v > kMaxGridSide) throw InputError(path, "implausible " + key + " " + std::to_string(v));
  return static_cast<int>(v);
}
}  // namespace

GridMap load_movingai_map(const std::string& path) {
  std::ifstream in = open_or_throw(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind("type", 0) != 0)
    throw InputError(path, "not a Moving AI map: the first line must be 'type octile'");
  const int h = header_value(in, path, "height");
  const int w = header_value(in, path, "width");
  if (!std::getline(in, line) || line.rfind("map", 0) != 0) throw InputError(path, "malformed header: expected 'map'");
  const long long cells = static_cast<long long>(w) * h;
  if (cells > kMaxGridCells)
    throw InputError(path, "the header announces " + std::to_string(w) + " x " + std::to_string(h) + " = " +
                               std::to_string(cells) + " cells, more than the limit of " + std::to_string(kMaxGridCells));
  // The rows first (as much memory as the file), the grid once they are all there.
  std::vector<std::string> rows;
  for (int y = 0; y < h; ++y) {
    if (!std::getline(in, line))
      throw InputError(path, "truncated: " + std::to_string(h) + " rows announced, " + std::to_string(y) + " found");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) != w)
      throw InputError(path, "row " + std::to_string(y) + " has " + std::to_string(line.size()) + " cells, width is " + std::to_string(w));
    for (int x = 0; x < w; ++x) {
      const char c = line[x];
      if (c != '.' && c != 'G' && c != 'S' && c != '@' && c != 'O' && c != 'T' && c != 'W')
        throw InputError(path, "row " + std::to_string(y) + " column " + std::to_string(x) + ": unknown cell '" + std::string(1, c) + "'");
    }
    rows.push_back(line);
  }
  GridMap m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[y][x];
      m.set(x, y, c == '@' || c == 'O' || c == 'T' || c == 'W');
    }
  return m;
}

std::vector<Scenario> load_movingai_scen(const std::string& path) {
  std::ifstream in = open_or_throw(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind("version", 0) != 0) throw InputError(path, "not a Moving AI scenario file: missing 'version'");
  std::vector<Scenario> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    std::istringstream ls(line);
    Scenario s;
    std::string map;
    int w, h;
    if (!(ls >> s.bucket >> map >> w >> h >> s.start_x >> s.start_y >> s.goal_x >> s.goal_y >> s.optimal_length))
      throw InputError(path, "line " + std::to_string(lineno) + " is malformed");
    out.push_back(s);
  }
  if (out.empty()) throw InputError(path, "no scenarios");
  return out;
}

}  // namespace arborist
