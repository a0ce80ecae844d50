// arborist_regmap_doc: renders the register map tables.
//
//   arborist_regmap_doc                 the listing (one line per register, fields indented)
//   arborist_regmap_doc --markdown      the generated Markdown section
//   arborist_regmap_doc --readme FILE   rewrites the generated section of FILE in place
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "regmap_markdown.hpp"

namespace doc = arborist::regmap::doc;

static int usage() {
  std::fprintf(stderr, "usage: arborist_regmap_doc [--markdown | --readme FILE]\n");
  return 2;
}

int main(int argc, char** argv) {
  if (argc == 1) {
    std::fputs(doc::listing().c_str(), stdout);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--markdown") == 0) {
    std::fputs(doc::markdown().c_str(), stdout);
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--readme") == 0) {
    std::ifstream in(argv[2]);
    if (!in) {
      std::fprintf(stderr, "arborist_regmap_doc: cannot read %s\n", argv[2]);
      return 2;
    }
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    const size_t begin = text.find(doc::kBeginMarker);
    const size_t end = text.find(doc::kEndMarker);
    if (begin == std::string::npos || end == std::string::npos || end < begin) {
      std::fprintf(stderr, "arborist_regmap_doc: %s has no generated section (markers \"%s\" ... \"%s\")\n", argv[2],
                   doc::kBeginMarker, doc::kEndMarker);
      return 2;
    }
    size_t after = end + std::strlen(doc::kEndMarker);
    if (after < text.size() && text[after] == '\n') ++after;
    const std::string updated = text.substr(0, begin) + doc::markdown() + text.substr(after);
    std::ofstream out(argv[2], std::ios::trunc);
    out << updated;
    if (!out) {
      std::fprintf(stderr, "arborist_regmap_doc: cannot write %s\n", argv[2]);
      return 2;
    }
    return 0;
  }
  return usage();
}
