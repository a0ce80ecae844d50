// arborist_regmap_doc: renders the register map tables.
//
//   arborist_regmap_doc                 the listing (one line per register, fields indented)
//   arborist_regmap_doc --markdown      the generated Markdown section
//   arborist_regmap_doc --readme FILE   rewrites the generated section of FILE in place
//   arborist_regmap_doc --sv-package FILE   writes the SystemVerilog package (arborist_regs_pkg.sv)
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#include "regmap_markdown.hpp"
#include "regmap_sv.hpp"

namespace doc = arborist::regmap::doc;

static int usage() {
  std::fprintf(stderr, "usage: arborist_regmap_doc [--markdown | --readme FILE | --sv-package FILE]\n");
  return 2;
}

// Writes `text` to `path`: 0, or 2 with a message.
static int write_file(const char* path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) {
    std::fprintf(stderr, "arborist_regmap_doc: cannot write %s\n", path);
    return 2;
  }
  return 0;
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
    return write_file(argv[2], text.substr(0, begin) + doc::markdown() + text.substr(after));
  }
  if (argc == 3 && std::strcmp(argv[1], "--sv-package") == 0) {
    std::string text;
    try {
      text = arborist::regmap::sv::package();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "arborist_regmap_doc: %s\n", e.what());
      return 2;
    }
    return write_file(argv[2], text);
  }
  return usage();
}
