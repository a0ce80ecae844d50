#pragma once
// The text of the debugger's `monitor` commands about the accelerator: its registers decoded
// through the register map (vp/regmap: kRegisters, kFields, the enumerations, float32), and its
// counters.
#include <string>

namespace arborist::vp {

class AccelRegBlock;
class CounterList;

// Every register of the map in its order, or only the one called `name` (case-insensitive) when
// name is not empty: a line "NAME  +0xOFFSET ACCESS 0xVALUE" (float32 registers add the number),
// then a line per field, "  .FIELD = VALUE" with the enumerator's name where the field holds an
// enumeration. False, with a message in `out`, when there is no register of that name.
bool format_accel_registers(const AccelRegBlock& regs, const std::string& name, std::string& out);

// One "name  value" line per counter, in the list's order; a note when the list is empty.
std::string format_counters(const CounterList& list, const std::string& empty_note);

}  // namespace arborist::vp
