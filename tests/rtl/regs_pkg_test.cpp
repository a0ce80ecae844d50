// The SystemVerilog register package (arborist_regs_pkg.sv, generated from arborist_regs.def)
// against the register map as the C++ header expands it: every constant, register offset, reset
// value and access kind, field position, width and mask, and enumeration value is in the package
// with its value, and nothing else is. The package is read as text (its `NAME = literal` items);
// `verilator --lint-only` (rtl.lint.arborist_regs_pkg) checks that it is valid SystemVerilog.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "arborist/regmap/arborist_regs.hpp"

namespace rm = arborist::regmap;

namespace {

struct Item {
  unsigned bits = 0;  // 0: an unsized decimal (an int unsigned) or a name
  uint64_t value = 0;
  std::string name;  // the right-hand side when it is a name (ACCESS_RO)
};

// Every `NAME = literal` of the package outside comments, by name; a name given twice is reported.
std::map<std::string, Item> items(const std::string& source, std::vector<std::string>& problems) {
  const std::string text = std::regex_replace(source, std::regex("//[^\n]*"), "");
  std::map<std::string, Item> out;
  // NAME = 12'h050 | 8'd17 | 4 | ACCESS_RO, then ; or , or the line's end
  static const std::regex item(
      R"(\b([A-Za-z_]\w*)\s*=\s*(?:(\d+)'([hd])([0-9A-Fa-f_]+)|(\d+)|([A-Za-z_]\w*))\s*[;,\n])");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    Item v;
    if (m[2].matched) {
      v.bits = static_cast<unsigned>(std::stoul(m[2]));
      std::string digits = m[4];
      digits.erase(std::remove(digits.begin(), digits.end(), '_'), digits.end());
      v.value = std::stoull(digits, nullptr, m[3] == "h" ? 16 : 10);
    } else if (m[5].matched) {
      v.value = std::stoull(m[5]);
    } else {
      v.name = m[6];
    }
    if (!out.emplace(m[1], v).second) problems.push_back(std::string(m[1]) + ": given twice");
  }
  return out;
}

std::string upper_snake(const char* camel) {
  std::string s;
  for (const char* p = camel; *p; ++p) {
    if (p != camel && std::isupper(static_cast<unsigned char>(*p)) && std::islower(static_cast<unsigned char>(p[-1])))
      s += '_';
    s += static_cast<char>(std::toupper(static_cast<unsigned char>(*p)));
  }
  return s;
}

// What in `text` differs from the register map; empty when the package is the map.
std::vector<std::string> mismatches(const std::string& text) {
  std::vector<std::string> bad;
  const std::map<std::string, Item> got = items(text, bad);
  std::set<std::string> expected;
  const auto want = [&](const std::string& name, unsigned bits, uint64_t value) {
    expected.insert(name);
    const auto it = got.find(name);
    if (it == got.end()) return bad.push_back(name + ": missing");
    if (!it->second.name.empty() || it->second.bits != bits || it->second.value != value)
      bad.push_back(name + ": expected " + std::to_string(bits) + "'d" + std::to_string(value) + ", found " +
                    (it->second.name.empty()
                         ? std::to_string(it->second.bits) + "'d" + std::to_string(it->second.value)
                         : it->second.name));
  };
  const auto want_name = [&](const std::string& name, const std::string& value) {
    expected.insert(name);
    const auto it = got.find(name);
    if (it == got.end()) return bad.push_back(name + ": missing");
    if (it->second.name != value) bad.push_back(name + ": expected " + value + ", found " + it->second.name);
  };
  const rm::Access kinds[] = {rm::Access::RW, rm::Access::RO, rm::Access::W1C, rm::Access::W1S, rm::Access::WO};
  for (unsigned k = 0; k < 5; ++k) want(std::string("ACCESS_") + rm::to_string(kinds[k]), 3, k);
  for (const rm::ConstantInfo& c : rm::kConstants) want(c.name, 32, c.value);
  for (const rm::RegisterInfo& r : rm::kRegisters) {
    want(std::string(r.name) + "_OFFSET", 12, r.offset);
    want(std::string(r.name) + "_RESET", 32, r.reset);
    want_name(std::string(r.name) + "_ACCESS", std::string("ACCESS_") + rm::to_string(r.access));
  }
  for (const rm::FieldInfo& f : rm::kFields) {
    const std::string n = std::string(f.reg) + "_" + f.name;
    want(n + "_LSB", 0, f.lsb);
    want(n + "_WIDTH", 0, f.width);
    want(n + "_MASK", 32, f.mask);
  }
  for (const rm::EnumInfo& e : rm::kEnums) {
    // As wide as the field its description names ("REG.FIELD: ..."), else 32 bits.
    unsigned w = 32;
    for (const rm::FieldInfo& f : rm::kFields)
      if (std::string(e.description).rfind(std::string(f.reg) + "." + f.name + ":", 0) == 0) w = f.width;
    for (size_t i = 0; i < e.count; ++i) want(upper_snake(e.name) + "_" + e.values[i].name, w, e.values[i].value);
    std::string type = upper_snake(e.name) + "_e";
    for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (text.find("} " + type + ";") == std::string::npos) bad.push_back(type + ": no typedef");
  }
  for (const auto& [name, item] : got)
    if (!expected.count(name)) bad.push_back(name + ": not in the register map");
  return bad;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += "  " + x + "\n";
  return s;
}

}  // namespace

TEST(RegsPkg, EveryRegisterFieldAndCodeWithItsValue) {
  const std::string text = read(ARBORIST_REGS_PKG);
  ASSERT_FALSE(text.empty()) << ARBORIST_REGS_PKG << ": missing or empty";
  const std::vector<std::string> bad = mismatches(text);
  EXPECT_TRUE(bad.empty()) << ARBORIST_REGS_PKG << " differs from arborist_regs.def:\n" << joined(bad);
}

// The check catches a package that is out of step: a changed offset, a lost field, an extra item.
TEST(RegsPkg, CatchesAPackageOutOfStep) {
  std::string text = read(ARBORIST_REGS_PKG);
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("NUM_SAMPLES_OFFSET = 12'h050;", "NUM_SAMPLES_OFFSET = 12'h054;");
  replace("localparam int unsigned STATUS_STATE_WIDTH = 4;", "");
  replace("ERROR_CODE_ABORTED = 8'h11", "ERROR_CODE_ABORTED = 8'h12");
  replace("endpackage", "localparam logic [31:0] STALE = 32'h0;\nendpackage");
  const std::string all = joined(mismatches(text));
  EXPECT_NE(all.find("NUM_SAMPLES_OFFSET: expected 12'd80, found 12'd84"), std::string::npos) << all;
  EXPECT_NE(all.find("STATUS_STATE_WIDTH: missing"), std::string::npos) << all;
  EXPECT_NE(all.find("ERROR_CODE_ABORTED: expected 8'd17, found 8'd18"), std::string::npos) << all;
  EXPECT_NE(all.find("STALE: not in the register map"), std::string::npos) << all;
}
