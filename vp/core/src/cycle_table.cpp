#include <cstddef>

#include "arborist/vp/core/rv32_core.h"

namespace arborist::vp {
namespace {

struct Entry {
  const char* name;
  uint32_t CycleTable::*field;
  const char* description;
};

const Entry kEntries[] = {
    {"alu", &CycleTable::alu, "lui, auipc, register-immediate and register-register ALU instructions"},
    {"branch_taken", &CycleTable::branch_taken, "a conditional branch that is taken"},
    {"branch_not_taken", &CycleTable::branch_not_taken, "a conditional branch that falls through"},
    {"jump", &CycleTable::jump, "jal, jalr (and c.j, c.jal, c.jr, c.jalr)"},
    {"load", &CycleTable::load, "lb, lh, lw, lbu, lhu, before the memory's wait cycles"},
    {"store", &CycleTable::store, "sb, sh, sw, before the memory's wait cycles"},
    {"mul", &CycleTable::mul, "mul, mulh, mulhsu, mulhu"},
    {"div", &CycleTable::div, "div, divu, rem, remu"},
    {"csr", &CycleTable::csr, "csrrw, csrrs, csrrc and their immediate forms"},
    {"system", &CycleTable::system, "ecall, ebreak, mret, fence.i"},
    {"fence", &CycleTable::fence, "fence"},
    {"wfi", &CycleTable::wfi, "wfi (the instruction; the sleep after it is idle time)"},
    {"trap_entry", &CycleTable::trap_entry, "entering a trap handler, added to the trapping instruction's cycles"},
};

const Entry* find(const std::string& name) {
  for (const Entry& e : kEntries)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace

const CycleTable& CycleTable::defaults() {
  static const CycleTable table;
  return table;
}

bool CycleTable::set(const std::string& name, uint32_t cycles) {
  const Entry* e = find(name);
  if (!e) return false;
  this->*(e->field) = cycles;
  return true;
}

bool CycleTable::get(const std::string& name, uint32_t& cycles) const {
  const Entry* e = find(name);
  if (!e) return false;
  cycles = this->*(e->field);
  return true;
}

std::vector<std::string> CycleTable::names() {
  std::vector<std::string> out;
  for (const Entry& e : kEntries) out.emplace_back(e.name);
  return out;
}

std::string CycleTable::description(const std::string& name) {
  const Entry* e = find(name);
  return e ? e->description : "";
}

}  // namespace arborist::vp
