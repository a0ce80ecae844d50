// The register map is consistent: registers 4-aligned, inside the block, not overlapping,
// uniquely named; fields inside 32 bits, not overlapping, on existing registers; enumerations
// unique and fitting their fields; the platform regions disjoint; the README's rendering and
// the firmware's linker script agree with the tables.
//
// The header's static_asserts are off here, so that a broken def file compiles and these
// tests name the offending entries.
#define ARBORIST_REGMAP_NO_STATIC_CHECKS 1
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../tools/regmap_markdown.hpp"

using namespace arborist::regmap;

namespace {

std::string read_text(const char* path) {
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

TEST(Regmap, HasRegisters) {
  EXPECT_GT(kNumRegisters, 40u);
  EXPECT_GT(kNumFields, 20u);
  EXPECT_TRUE(check::all());
}

TEST(Regmap, OffsetsAre4AlignedAndInsideTheBlock) {
  for (const RegisterInfo& r : kRegisters) {
    EXPECT_EQ(r.offset % 4u, 0u) << r.name;
    EXPECT_LE(r.offset + 4u, ARBORIST_ACCEL_SIZE) << r.name;
  }
}

TEST(Regmap, NoTwoRegistersOverlap) {
  std::vector<std::pair<uint32_t, const char*>> regs;
  for (const RegisterInfo& r : kRegisters) regs.emplace_back(r.offset, r.name);
  std::sort(regs.begin(), regs.end());
  for (size_t i = 1; i < regs.size(); ++i) {
    EXPECT_GE(regs[i].first, regs[i - 1].first + 4u) << regs[i - 1].second << " and " << regs[i].second;
  }
}

TEST(Regmap, RegisterNamesAreUnique) {
  std::set<std::string> names;
  for (const RegisterInfo& r : kRegisters) EXPECT_TRUE(names.insert(r.name).second) << r.name;
}

TEST(Regmap, DescriptionsAreNotEmpty) {
  for (const RegisterInfo& r : kRegisters) EXPECT_GT(std::string(r.description).size(), 5u) << r.name;
  for (const FieldInfo& f : kFields) EXPECT_GT(std::string(f.description).size(), 5u) << f.reg << "." << f.name;
}

TEST(Regmap, FieldsFitIn32BitsAndBelongToARegister) {
  for (const FieldInfo& f : kFields) {
    EXPECT_GE(f.width, 1u) << f.reg << "." << f.name;
    EXPECT_LE(f.lsb + f.width, 32u) << f.reg << "." << f.name;
    const RegisterInfo* r = find_register(f.reg);
    ASSERT_NE(r, nullptr) << f.reg;
    EXPECT_EQ(r->offset, f.offset) << f.reg << "." << f.name;
  }
}

TEST(Regmap, FieldsOfARegisterDoNotOverlap) {
  for (size_t i = 0; i < kNumFields; ++i) {
    for (size_t j = i + 1; j < kNumFields; ++j) {
      if (kFields[i].offset != kFields[j].offset) continue;
      EXPECT_EQ(kFields[i].mask & kFields[j].mask, 0u)
          << kFields[i].reg << "." << kFields[i].name << " and " << kFields[j].reg << "." << kFields[j].name;
      EXPECT_STRNE(kFields[i].name, kFields[j].name) << kFields[i].reg;
    }
  }
}

TEST(Regmap, ResetValuesUseOnlyDefinedBits) {
  for (const RegisterInfo& r : kRegisters) {
    EXPECT_EQ(r.reset & ~defined_bits(r.offset), 0u) << r.name << " reset " << std::hex << r.reset;
  }
}

TEST(Regmap, ReadOnlyCountersAndResultsResetToZero) {
  for (const RegisterInfo& r : kRegisters) {
    // Above the results: the second block of data addresses (spill regions, counter snapshot)
    // and the counter window's index are configuration; everything else there is RO.
    const bool config = (r.offset >= offset_of(Reg::HEAP_SPILL_ADDR) && r.offset <= offset_of(Reg::HOST_KD_BYTES)) ||
                        r.offset == offset_of(Reg::COUNTER_SELECT);
    if (config) {
      EXPECT_EQ(r.access, Access::RW) << r.name;
      EXPECT_EQ(r.reset, 0u) << r.name;
    } else if (r.offset >= offset_of(Reg::PATH_POINTS)) {
      EXPECT_EQ(r.access, Access::RO) << r.name;
      EXPECT_EQ(r.reset, 0u) << r.name;
    }
  }
}

TEST(Regmap, EnumerationsAreUniqueAndFitTheirFields) {
  for (const EnumInfo& e : kEnums) {
    std::set<std::string> names;
    std::set<uint32_t> values;
    for (size_t i = 0; i < e.count; ++i) {
      EXPECT_TRUE(names.insert(e.values[i].name).second) << e.name << "::" << e.values[i].name;
      EXPECT_TRUE(values.insert(e.values[i].value).second) << e.name << "::" << e.values[i].name;
    }
  }
  EXPECT_TRUE((check::enum_fits_field<Variant, field::VARIANT_VARIANT>()));
  EXPECT_TRUE((check::enum_fits_field<State, field::STATUS_STATE>()));
  EXPECT_TRUE((check::enum_fits_field<ErrorCode, field::ERROR_CODE_CODE>()));
  EXPECT_TRUE((check::enum_fits_field<MapKind, field::MAP_KIND_KIND>()));
  EXPECT_TRUE((check::enum_fits_field<EdgeMode, field::EDGE_MODE_MODE>()));
}

TEST(Regmap, TheIssueFixedValues) {
  EXPECT_EQ(ARBORIST_ACCEL_BASE, 0x10000000u);
  EXPECT_EQ(static_cast<uint32_t>(Variant::FMT), 0u);
  EXPECT_EQ(static_cast<uint32_t>(Variant::ARBORIST), 1u);
  EXPECT_EQ(static_cast<uint32_t>(Variant::BFMT), 2u);
  EXPECT_EQ(static_cast<uint32_t>(Variant::IAFMT), 3u);
  EXPECT_EQ(static_cast<uint32_t>(Variant::IABFMT), 4u);
  EXPECT_EQ(static_cast<uint32_t>(ErrorCode::NONE), 0u);
  EXPECT_EQ(info(Reg::ID).reset, ARBORIST_ACCEL_ID_VALUE);
  EXPECT_EQ(info(Reg::IRQ_STATUS).access, Access::W1C);
  EXPECT_EQ(info(Reg::CTRL).access, Access::W1S);
  EXPECT_EQ(info(Reg::STATUS).access, Access::RO);
  EXPECT_EQ(info(Reg::IRQ_ENABLE).access, Access::RW);
  EXPECT_STREQ(info(Reg::NUM_SAMPLES).name, "NUM_SAMPLES");
}

TEST(Regmap, FieldAccessorsRoundTrip) {
  uint32_t w = 0;
  w = set<field::STATUS_STATE>(w, static_cast<uint32_t>(State::SEARCH));
  w = set<field::STATUS_BUSY>(w, 1);
  EXPECT_EQ(w, 0x31u);
  EXPECT_EQ(get<field::STATUS_STATE>(w), 3u);
  EXPECT_EQ(make<field::ERROR_REG_VALID>(1), 0x80000000u);
  EXPECT_EQ(field::VERSION_MAJOR::mask, 0xFFFF0000u);
  EXPECT_EQ(defined_bits(Reg::NUM_SAMPLES), 0xFFFFFFFFu);
  EXPECT_EQ(defined_bits(Reg::IRQ_STATUS), 0x7u);  // DONE, ERROR, HOST_BUILD
}

TEST(Regmap, LookupsAndNames) {
  EXPECT_EQ(find_register(0x3FCu), nullptr);
  ASSERT_NE(find_register(0x050u), nullptr);
  EXPECT_STREQ(find_register(0x050u)->name, "NUM_SAMPLES");
  EXPECT_STREQ(to_string(ErrorCode::CAPACITY_HEAP), "CAPACITY_HEAP");
  EXPECT_STREQ(to_string(static_cast<MapKind>(99)), "?");
  Variant v = Variant::FMT;
  EXPECT_TRUE(parse_enum("IABFMT", v));
  EXPECT_EQ(v, Variant::IABFMT);
  EXPECT_FALSE(parse_enum("iabfmt", v));
  EXPECT_TRUE(is_float32(info(Reg::RADIUS)));
  EXPECT_FALSE(is_float32(info(Reg::NUM_SAMPLES)));
  for (uint32_t d = 0; d < ARBORIST_MAX_DIMS; ++d) {
    EXPECT_EQ(std::string(info(start_reg(d)).name), "START" + std::to_string(d));
    EXPECT_EQ(std::string(info(goal_reg(d)).name), "GOAL" + std::to_string(d));
  }
}

TEST(Regmap, PlatformRegionsAreDisjointAndAgree) {
  EXPECT_TRUE(platform::check::regions_disjoint());
  EXPECT_EQ(platform::ACCEL_BASE, ARBORIST_ACCEL_BASE);
  EXPECT_EQ(platform::RAM_BASE, 0x80000000u);
  EXPECT_EQ(platform::RAM_SIZE, 64u << 20);
  EXPECT_EQ(platform::UART_BASE, 0x10010000u);
  EXPECT_EQ(platform::CLINT_BASE, 0x02000000u);
  EXPECT_EQ(platform::CLINT_MTIMECMP_LO, 0x4000u);
  EXPECT_EQ(platform::CLINT_MTIME_LO, 0xBFF8u);
}

#ifdef ARBORIST_FIRMWARE_LINK_LD
TEST(Regmap, FirmwareLinkerScriptPlacesRamWherePlatformSays) {
  const std::string ld = read_text(ARBORIST_FIRMWARE_LINK_LD);
  ASSERT_FALSE(ld.empty()) << ARBORIST_FIRMWARE_LINK_LD;
  EXPECT_NE(ld.find("ORIGIN = 0x80000000"), std::string::npos) << "link.ld: RAM origin";
  EXPECT_NE(ld.find("LENGTH = 64M"), std::string::npos) << "link.ld: RAM length";
}
#endif

#ifdef ARBORIST_REGMAP_README
TEST(Regmap, ReadmeHoldsTheCurrentRendering) {
  const std::string readme = read_text(ARBORIST_REGMAP_README);
  const std::string generated = doc::markdown();
  EXPECT_NE(readme.find(generated), std::string::npos)
      << "vp/regmap/README.md is out of date: run arborist_regmap_doc --readme vp/regmap/README.md";
}
#endif
