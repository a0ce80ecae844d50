#include "arborist/vp/soc/accel_monitor.hpp"

#include <algorithm>
#include <cctype>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/control/accel_reg_block.hpp"

namespace arborist::vp {
namespace {

namespace rm = regmap;

bool same_name(const char* a, const std::string& b) {
  if (std::strlen(a) != b.size()) return false;
  for (size_t i = 0; i < b.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// The enumeration a field holds: the one whose description starts with "REG.FIELD:".
const rm::EnumInfo* enum_of(const rm::FieldInfo& f) {
  const std::string prefix = std::string(f.reg) + "." + f.name + ":";
  for (const rm::EnumInfo& e : rm::kEnums)
    if (std::strncmp(e.description, prefix.c_str(), prefix.size()) == 0) return &e;
  return nullptr;
}

const char* enumerator(const rm::EnumInfo& e, uint32_t v) {
  for (size_t i = 0; i < e.count; ++i)
    if (e.values[i].value == v) return e.values[i].name;
  return nullptr;
}

void append_register(const AccelRegBlock& regs, const rm::RegisterInfo& r, size_t width, std::string& out) {
  const uint32_t v = regs.value(static_cast<rm::Reg>(r.offset));
  char line[160];
  std::snprintf(line, sizeof line, "%-*s +0x%03" PRIx32 " %-3s 0x%08" PRIx32, static_cast<int>(width), r.name,
                r.offset, rm::to_string(r.access), v);
  out += line;
  if (rm::is_float32(r)) {
    float f;
    std::memcpy(&f, &v, sizeof f);
    std::snprintf(line, sizeof line, "  float32 %.9g", static_cast<double>(f));
    out += line;
  }
  out += '\n';
  for (const rm::FieldInfo& f : rm::kFields) {
    if (f.offset != r.offset) continue;
    const uint32_t fv = (v & f.mask) >> f.lsb;
    if (f.width == 1) std::snprintf(line, sizeof line, "    .%s = %" PRIu32, f.name, fv);
    else std::snprintf(line, sizeof line, "    .%s = %" PRIu32 " (0x%" PRIx32 ")", f.name, fv, fv);
    out += line;
    if (const rm::EnumInfo* e = enum_of(f)) {
      const char* n = enumerator(*e, fv);
      out += std::string(" ") + e->name + "::" + (n ? n : "?");
    }
    out += '\n';
  }
}

}  // namespace

bool format_accel_registers(const AccelRegBlock& regs, const std::string& name, std::string& out) {
  size_t width = 0;
  for (const rm::RegisterInfo& r : rm::kRegisters) width = std::max(width, std::strlen(r.name));
  bool any = false;
  for (const rm::RegisterInfo& r : rm::kRegisters) {
    if (!name.empty() && !same_name(r.name, name)) continue;
    append_register(regs, r, width, out);
    any = true;
  }
  if (!any) out = "monitor regs: no accelerator register is called '" + name + "' (`monitor regs` lists them all)\n";
  return any;
}

std::string format_counters(const CounterList& list, const std::string& empty_note) {
  if (list.entries().empty()) return empty_note + "\n";
  std::ostringstream os;
  list.print(os);
  return os.str();
}

}  // namespace arborist::vp
