#pragma once
// ArboristAccel register map, expanded from vp/regmap/arborist_regs.def (the one source).
//
// Usable from the freestanding firmware (C++17, no libstdc++: only <stdint.h>/<stddef.h>, no
// std::) and from the host VP and tests. Everything is constexpr:
//
//   ARBORIST_ACCEL_BASE, ...               block constants (uint32_t)
//   Reg::NUM_SAMPLES                       register offsets (enum class Reg : uint32_t)
//   field::CTRL_START::mask / lsb / width  bit fields (get<F>(word), make<F>(value), set<F>(...))
//   Variant::ARBORIST, ErrorCode::..., ... enumerations, to_string(), parse_enum()
//   kRegisters[] / kFields[] / kEnums[]    tables for decoding, listings and docs
//   find_register(offset), info(Reg), defined_bits(offset), is_float32(info)
//
// Compile-time checks at the end reject a def file with overlapping or misaligned registers,
// overlapping fields or duplicate names (define ARBORIST_REGMAP_NO_STATIC_CHECKS to turn them
// off, as the regmap test does so that it can name the offender).
#include <stddef.h>
#include <stdint.h>

namespace arborist {
namespace regmap {

// ---- Access kinds -----------------------------------------------------------------------

enum class Access : uint8_t {
  RW,   // read/write
  RO,   // read-only, writes ignored
  W1C,  // write 1 to clear
  W1S,  // write 1 to trigger a self-clearing command, reads 0
  WO,   // write-only, reads 0
};

constexpr const char* to_string(Access a) {
  switch (a) {
    case Access::RW: return "RW";
    case Access::RO: return "RO";
    case Access::W1C: return "W1C";
    case Access::W1S: return "W1S";
    case Access::WO: return "WO";
  }
  return "?";
}
constexpr bool readable(Access a) { return a == Access::RW || a == Access::RO || a == Access::W1C; }
constexpr bool writable(Access a) { return a != Access::RO; }

namespace detail {
constexpr uint32_t bit_mask(uint32_t lsb, uint32_t width) {
  return width == 0 ? 0u : width >= 32 ? (0xFFFFFFFFu << lsb) : (((1u << width) - 1u) << lsb);
}
constexpr bool str_eq(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}
constexpr bool starts_with(const char* s, const char* prefix) {
  while (*prefix != '\0') {
    if (*s++ != *prefix++) return false;
  }
  return true;
}
}  // namespace detail

// ---- Constants ----------------------------------------------------------------------------

#define ARBORIST_CONST(NAME, VALUE, DESC) inline constexpr uint32_t NAME = VALUE;
#include "../../../arborist_regs.def"

struct ConstantInfo {
  const char* name;
  uint32_t value;
  const char* description;
};

inline constexpr ConstantInfo kConstants[] = {
#define ARBORIST_CONST(NAME, VALUE, DESC) {#NAME, VALUE, DESC},
#include "../../../arborist_regs.def"
};
inline constexpr size_t kNumConstants = sizeof(kConstants) / sizeof(kConstants[0]);

// ---- Registers ----------------------------------------------------------------------------

// The enumerator's value is the register's byte offset from ARBORIST_ACCEL_BASE.
enum class Reg : uint32_t {
#define ARBORIST_REG(NAME, OFFSET, ACCESS, RESET, DESC) NAME = OFFSET,
#include "../../../arborist_regs.def"
};

constexpr uint32_t offset_of(Reg r) { return static_cast<uint32_t>(r); }
constexpr uint32_t address_of(Reg r) { return ARBORIST_ACCEL_BASE + static_cast<uint32_t>(r); }

struct RegisterInfo {
  const char* name;
  uint32_t offset;
  Access access;
  uint32_t reset;
  const char* description;
};

inline constexpr RegisterInfo kRegisters[] = {
#define ARBORIST_REG(NAME, OFFSET, ACCESS, RESET, DESC) {#NAME, OFFSET, Access::ACCESS, RESET, DESC},
#include "../../../arborist_regs.def"
};
inline constexpr size_t kNumRegisters = sizeof(kRegisters) / sizeof(kRegisters[0]);

// ---- Fields -------------------------------------------------------------------------------

// One type per field: field::CTRL_START::reg, ::lsb, ::width, ::mask, ::name.
namespace field {
#define ARBORIST_FIELD(REG, FIELD, LSB, WIDTH, DESC)                                  \
  struct REG##_##FIELD {                                                               \
    static constexpr Reg reg = Reg::REG;                                               \
    static constexpr uint32_t lsb = LSB;                                               \
    static constexpr uint32_t width = WIDTH;                                           \
    static constexpr uint32_t mask = ::arborist::regmap::detail::bit_mask(LSB, WIDTH); \
    static constexpr const char* name = #FIELD;                                        \
  };
#include "../../../arborist_regs.def"
}  // namespace field

// The value of field F in a register word, a word holding `value` in F, and `word` with F
// replaced by `value`.
template <class F>
constexpr uint32_t get(uint32_t word) {
  return (word & F::mask) >> F::lsb;
}
template <class F>
constexpr uint32_t make(uint32_t value) {
  return (value << F::lsb) & F::mask;
}
template <class F>
constexpr uint32_t set(uint32_t word, uint32_t value) {
  return (word & ~F::mask) | make<F>(value);
}

struct FieldInfo {
  const char* reg;
  const char* name;
  uint32_t offset;  // of the register
  uint32_t lsb;
  uint32_t width;
  uint32_t mask;
  const char* description;
};

inline constexpr FieldInfo kFields[] = {
#define ARBORIST_FIELD(REG, FIELD, LSB, WIDTH, DESC) \
  {#REG, #FIELD, static_cast<uint32_t>(Reg::REG), LSB, WIDTH, detail::bit_mask(LSB, WIDTH), DESC},
#include "../../../arborist_regs.def"
};
inline constexpr size_t kNumFields = sizeof(kFields) / sizeof(kFields[0]);

// ---- Enumerations -------------------------------------------------------------------------

#define ARBORIST_ENUM_BEGIN(ENUM, DESC) enum class ENUM : uint32_t {
#define ARBORIST_ENUM_VALUE(ENUM, NAME, VALUE, DESC) NAME = VALUE,
#define ARBORIST_ENUM_END(ENUM) \
  }                             \
  ;
#include "../../../arborist_regs.def"

struct EnumValueInfo {
  const char* name;
  uint32_t value;
  const char* description;
};

#define ARBORIST_ENUM_BEGIN(ENUM, DESC) inline constexpr EnumValueInfo k##ENUM##Values[] = {
#define ARBORIST_ENUM_VALUE(ENUM, NAME, VALUE, DESC) {#NAME, VALUE, DESC},
#define ARBORIST_ENUM_END(ENUM) \
  }                             \
  ;
#include "../../../arborist_regs.def"

template <class E>
struct EnumTraits;

#define ARBORIST_ENUM_BEGIN(ENUM, DESC)                                                    \
  template <>                                                                              \
  struct EnumTraits<ENUM> {                                                                \
    static constexpr const char* name = #ENUM;                                             \
    static constexpr const EnumValueInfo* values = k##ENUM##Values;                        \
    static constexpr size_t count = sizeof(k##ENUM##Values) / sizeof(k##ENUM##Values[0]); \
  };
#include "../../../arborist_regs.def"

struct EnumInfo {
  const char* name;
  const char* description;
  const EnumValueInfo* values;
  size_t count;
};

inline constexpr EnumInfo kEnums[] = {
#define ARBORIST_ENUM_BEGIN(ENUM, DESC) \
  {#ENUM, DESC, k##ENUM##Values, sizeof(k##ENUM##Values) / sizeof(k##ENUM##Values[0])},
#include "../../../arborist_regs.def"
};
inline constexpr size_t kNumEnums = sizeof(kEnums) / sizeof(kEnums[0]);

// The enumerator's name ("?" for a value that is not one).
template <class E>
constexpr const char* to_string(E v) {
  for (size_t i = 0; i < EnumTraits<E>::count; ++i) {
    if (EnumTraits<E>::values[i].value == static_cast<uint32_t>(v)) return EnumTraits<E>::values[i].name;
  }
  return "?";
}
template <class E>
constexpr bool is_valid(uint32_t value) {
  for (size_t i = 0; i < EnumTraits<E>::count; ++i) {
    if (EnumTraits<E>::values[i].value == value) return true;
  }
  return false;
}
// Exact (case-sensitive) enumerator name to value; false if there is none.
template <class E>
constexpr bool parse_enum(const char* name, E& out) {
  for (size_t i = 0; i < EnumTraits<E>::count; ++i) {
    if (detail::str_eq(EnumTraits<E>::values[i].name, name)) {
      out = static_cast<E>(EnumTraits<E>::values[i].value);
      return true;
    }
  }
  return false;
}

// ---- Lookups ------------------------------------------------------------------------------

// The register at a byte offset, or nullptr.
// The index of the register at `offset` in kRegisters, kNumRegisters if there is none. (The
// static checks use indices: GCC does not fold pointer comparisons under -fsanitize=null.)
constexpr size_t register_index(uint32_t offset) {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    if (kRegisters[i].offset == offset) return i;
  }
  return kNumRegisters;
}
constexpr const RegisterInfo* find_register(uint32_t offset) {
  const size_t i = register_index(offset);
  return i < kNumRegisters ? &kRegisters[i] : nullptr;
}
constexpr const RegisterInfo* find_register(const char* name) {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    if (detail::str_eq(kRegisters[i].name, name)) return &kRegisters[i];
  }
  return nullptr;
}
constexpr const RegisterInfo& info(Reg r) { return kRegisters[register_index(static_cast<uint32_t>(r))]; }

// The bits a register defines: the union of its fields, or all 32 bits if it has none. Bits
// outside are reserved and must be written 0 (the query decoder refuses them).
constexpr uint32_t defined_bits(uint32_t offset) {
  uint32_t bits = 0;
  bool any = false;
  for (size_t i = 0; i < kNumFields; ++i) {
    if (kFields[i].offset == offset) {
      bits |= kFields[i].mask;
      any = true;
    }
  }
  return any ? bits : 0xFFFFFFFFu;
}
constexpr uint32_t defined_bits(Reg r) { return defined_bits(static_cast<uint32_t>(r)); }

// Registers holding binary32 bit patterns (their description starts with "float32").
constexpr bool is_float32(const RegisterInfo& r) { return detail::starts_with(r.description, "float32"); }

// The start/goal coordinate registers of dimension d (0 .. ARBORIST_MAX_DIMS - 1).
constexpr Reg start_reg(uint32_t d) { return static_cast<Reg>(static_cast<uint32_t>(Reg::START0) + 4u * d); }
constexpr Reg goal_reg(uint32_t d) { return static_cast<Reg>(static_cast<uint32_t>(Reg::GOAL0) + 4u * d); }

// ---- Consistency (used by the static checks and the regmap test) --------------------------

namespace check {
constexpr bool offsets_aligned_and_in_block() {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    if (kRegisters[i].offset % 4u != 0 || kRegisters[i].offset > ARBORIST_ACCEL_SIZE - 4u) return false;
  }
  return true;
}
constexpr bool offsets_unique() {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    for (size_t j = i + 1; j < kNumRegisters; ++j) {
      if (kRegisters[i].offset == kRegisters[j].offset) return false;
    }
  }
  return true;
}
constexpr bool register_names_unique() {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    for (size_t j = i + 1; j < kNumRegisters; ++j) {
      if (detail::str_eq(kRegisters[i].name, kRegisters[j].name)) return false;
    }
  }
  return true;
}
constexpr bool fields_fit() {
  for (size_t i = 0; i < kNumFields; ++i) {
    if (kFields[i].width == 0 || kFields[i].lsb + kFields[i].width > 32) return false;
  }
  return true;
}
constexpr bool fields_disjoint_and_unique() {
  for (size_t i = 0; i < kNumFields; ++i) {
    for (size_t j = i + 1; j < kNumFields; ++j) {
      if (kFields[i].offset != kFields[j].offset) continue;
      if ((kFields[i].mask & kFields[j].mask) != 0) return false;
      if (detail::str_eq(kFields[i].name, kFields[j].name)) return false;
    }
  }
  return true;
}
constexpr bool resets_within_fields() {
  for (size_t i = 0; i < kNumRegisters; ++i) {
    if ((kRegisters[i].reset & ~defined_bits(kRegisters[i].offset)) != 0) return false;
  }
  return true;
}
constexpr bool enums_unique() {
  for (size_t e = 0; e < kNumEnums; ++e) {
    for (size_t i = 0; i < kEnums[e].count; ++i) {
      for (size_t j = i + 1; j < kEnums[e].count; ++j) {
        if (kEnums[e].values[i].value == kEnums[e].values[j].value) return false;
        if (detail::str_eq(kEnums[e].values[i].name, kEnums[e].values[j].name)) return false;
      }
    }
  }
  return true;
}
// Every enumerator fits the field that holds it.
template <class E, class F>
constexpr bool enum_fits_field() {
  for (size_t i = 0; i < EnumTraits<E>::count; ++i) {
    if (EnumTraits<E>::values[i].value > (F::mask >> F::lsb)) return false;
  }
  return true;
}
constexpr bool coordinates_contiguous() {
  for (uint32_t d = 0; d < ARBORIST_MAX_DIMS; ++d) {
    if (register_index(static_cast<uint32_t>(start_reg(d))) == kNumRegisters) return false;
    if (register_index(static_cast<uint32_t>(goal_reg(d))) == kNumRegisters) return false;
    if (!is_float32(info(start_reg(d))) || !is_float32(info(goal_reg(d)))) return false;
  }
  return true;
}
constexpr bool all() {
  return offsets_aligned_and_in_block() && offsets_unique() && register_names_unique() && fields_fit() &&
         fields_disjoint_and_unique() && resets_within_fields() && enums_unique() &&
         enum_fits_field<Variant, field::VARIANT_VARIANT>() && enum_fits_field<State, field::STATUS_STATE>() &&
         enum_fits_field<ErrorCode, field::ERROR_CODE_CODE>() && enum_fits_field<MapKind, field::MAP_KIND_KIND>() &&
         enum_fits_field<EdgeMode, field::EDGE_MODE_MODE>() && coordinates_contiguous() &&
         info(Reg::ID).reset == ARBORIST_ACCEL_ID_VALUE && info(Reg::VERSION).reset == ARBORIST_REGMAP_VERSION &&
         ARBORIST_RESULT_HEADER_BYTES == 4u * EnumTraits<ResultWord>::count;
}
}  // namespace check

#ifndef ARBORIST_REGMAP_NO_STATIC_CHECKS
static_assert(check::offsets_aligned_and_in_block(), "arborist_regs.def: a register offset is not 4-aligned or lies outside the block");
static_assert(check::offsets_unique(), "arborist_regs.def: two registers share an offset");
static_assert(check::register_names_unique(), "arborist_regs.def: two registers share a name");
static_assert(check::fields_fit(), "arborist_regs.def: a field has width 0 or does not fit in 32 bits");
static_assert(check::fields_disjoint_and_unique(), "arborist_regs.def: two fields of a register overlap or share a name");
static_assert(check::resets_within_fields(), "arborist_regs.def: a reset value sets reserved bits");
static_assert(check::enums_unique(), "arborist_regs.def: an enumeration repeats a name or a value");
static_assert(check::all(), "arborist_regs.def: inconsistent register map (run regmap_test for details)");
#endif

}  // namespace regmap
}  // namespace arborist
