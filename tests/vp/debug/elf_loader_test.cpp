// The ELF loader: hand-built ELF32 files (header, program headers, .symtab/.strtab/.shstrtab)
// for the acceptances and every refusal, and real riscv64-unknown-elf-gcc output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "arborist/vp/loader/elf_loader.hpp"

namespace arborist::vp {
namespace {

void put16(std::vector<uint8_t>& b, size_t off, uint32_t v) {
  b[off] = static_cast<uint8_t>(v);
  b[off + 1] = static_cast<uint8_t>(v >> 8);
}
void put32(std::vector<uint8_t>& b, size_t off, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[off + i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t get32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

struct Seg {
  uint32_t type = 1;  // PT_LOAD
  uint32_t paddr = 0, vaddr = 0, memsz = 0, flags = 5;
  std::vector<uint8_t> data;
};

struct Sym {
  std::string name;
  uint32_t value = 0, size = 0;
  uint8_t info = 0x11;  // STB_GLOBAL, STT_OBJECT
  uint16_t shndx = 1;
};

// Where build() put things, so that tests can corrupt them.
struct Layout {
  size_t phoff = 0;
  std::vector<size_t> seg_offset;
  size_t strtab_off = 0, strtab_size = 0, symtab_off = 0, symtab_size = 0, shoff = 0;
  static constexpr size_t kSymtabShdr = 1, kStrtabShdr = 2;
};

// A little ELF writer: ELF header, program headers, segment bytes, .strtab, .symtab, .shstrtab,
// then the section header table [null, .symtab, .strtab, .shstrtab].
struct ElfBuilder {
  uint8_t cls = 1, data = 1;
  uint16_t type = 2, machine = 243;
  uint32_t entry = 0x80000000;
  std::vector<Seg> segs;
  std::vector<Sym> syms;
  bool sections = true;

  std::vector<uint8_t> build(Layout* out = nullptr) const {
    Layout l;
    std::vector<uint8_t> b(52, 0);
    l.phoff = b.size();
    b.resize(b.size() + 32 * segs.size());
    for (const Seg& s : segs) {
      l.seg_offset.push_back(b.size());
      b.insert(b.end(), s.data.begin(), s.data.end());
    }
    std::vector<uint8_t> strtab(1, 0);
    std::vector<uint32_t> name_off;
    for (const Sym& s : syms) {
      name_off.push_back(static_cast<uint32_t>(strtab.size()));
      strtab.insert(strtab.end(), s.name.begin(), s.name.end());
      strtab.push_back(0);
    }
    const std::string shstr = std::string("\0.symtab\0.strtab\0.shstrtab\0", 27);
    if (sections) {
      l.strtab_off = b.size();
      l.strtab_size = strtab.size();
      b.insert(b.end(), strtab.begin(), strtab.end());
      while (b.size() % 4) b.push_back(0);
      l.symtab_off = b.size();
      l.symtab_size = 16 * (syms.size() + 1);
      b.resize(b.size() + l.symtab_size, 0);
      for (size_t i = 0; i < syms.size(); ++i) {
        const size_t e = l.symtab_off + 16 * (i + 1);
        put32(b, e, name_off[i]);
        put32(b, e + 4, syms[i].value);
        put32(b, e + 8, syms[i].size);
        b[e + 12] = syms[i].info;
        put16(b, e + 14, syms[i].shndx);
      }
      const size_t shstr_off = b.size();
      b.insert(b.end(), shstr.begin(), shstr.end());
      while (b.size() % 4) b.push_back(0);
      l.shoff = b.size();
      b.resize(b.size() + 40 * 4, 0);
      auto shdr = [&](size_t i, uint32_t name, uint32_t type, size_t off, size_t size, uint32_t link,
                      uint32_t entsize) {
        const size_t s = l.shoff + 40 * i;
        put32(b, s, name);
        put32(b, s + 4, type);
        put32(b, s + 16, static_cast<uint32_t>(off));
        put32(b, s + 20, static_cast<uint32_t>(size));
        put32(b, s + 24, link);
        put32(b, s + 36, entsize);
      };
      shdr(1, 1, 2, l.symtab_off, l.symtab_size, 2, 16);   // .symtab -> .strtab
      shdr(2, 9, 3, l.strtab_off, l.strtab_size, 0, 0);    // .strtab
      shdr(3, 17, 3, shstr_off, shstr.size(), 0, 0);       // .shstrtab
    }
    // ELF header.
    b[0] = 0x7f, b[1] = 'E', b[2] = 'L', b[3] = 'F';
    b[4] = cls, b[5] = data, b[6] = 1;
    put16(b, 16, type);
    put16(b, 18, machine);
    put32(b, 20, 1);
    put32(b, 24, entry);
    put32(b, 28, segs.empty() ? 0 : static_cast<uint32_t>(l.phoff));
    put32(b, 32, sections ? static_cast<uint32_t>(l.shoff) : 0);
    put32(b, 36, 1);  // EF_RISCV_RVC
    put16(b, 40, 52);
    put16(b, 42, 32);
    put16(b, 44, static_cast<uint32_t>(segs.size()));
    put16(b, 46, 40);
    put16(b, 48, sections ? 4 : 0);
    put16(b, 50, sections ? 3 : 0);
    for (size_t i = 0; i < segs.size(); ++i) {
      const size_t p = l.phoff + 32 * i;
      put32(b, p, segs[i].type);
      put32(b, p + 4, static_cast<uint32_t>(l.seg_offset[i]));
      put32(b, p + 8, segs[i].vaddr);
      put32(b, p + 12, segs[i].paddr);
      put32(b, p + 16, static_cast<uint32_t>(segs[i].data.size()));
      put32(b, p + 20, segs[i].memsz);
      put32(b, p + 24, segs[i].flags);
      put32(b, p + 28, 4);
    }
    if (out) *out = l;
    return b;
  }
};

// The standard test program: text (16 bytes) at 0x80000000, data (8 bytes + 24 bss) at
// 0x80001000, a PT_NOTE-like segment that is not loaded, and a symbol table.
ElfBuilder standard() {
  ElfBuilder e;
  e.entry = 0x80000004;
  Seg text;
  text.paddr = text.vaddr = 0x80000000;
  text.data = {0x13, 0, 0, 0, 0x93, 0, 0x10, 0, 0x13, 1, 0x20, 0, 0x6f, 0, 0, 0};
  text.memsz = 16;
  Seg note;
  note.type = 4;
  note.data = {1, 2, 3, 4};
  note.memsz = 0;
  Seg data;
  data.paddr = 0x80001000;
  data.vaddr = 0x80001000;
  data.data = {1, 2, 3, 4, 5, 6, 7, 8};
  data.memsz = 32;
  data.flags = 6;
  e.segs = {text, note, data};
  e.syms = {
      {"main", 0x80000000, 16, 0x12, 1},      // global func
      {"tohost", 0x80001000, 8, 0x11, 2},     // global object
      {"fromhost", 0x80001008, 8, 0x11, 2},
      {"helper", 0x80000008, 4, 0x02, 1},     // local func
      {"dup", 0x11111111, 0, 0x00, 1},        // local first ...
      {"dup", 0x22222222, 0, 0x10, 1},        // ... then global: the global wins
      {"undefined_ext", 0, 0, 0x10, 0},       // SHN_UNDEF: left out
      {"a_section", 0x80000000, 0, 0x03, 1},  // STT_SECTION: left out
      {"probe.c", 0, 0, 0x04, 0xfff1},        // STT_FILE: left out
      {"__global_pointer$", 0x80001800, 0, 0x10, 0xfff1},  // SHN_ABS: kept
  };
  return e;
}

class ElfLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("elf_loader_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::vector<uint8_t>& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
  }
  // load_elf(path) must refuse with "<path>: ..." containing every one of `needles`.
  void expect_refused(const std::string& path, std::initializer_list<const char*> needles) {
    try {
      load_elf(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
      for (const char* n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
    }
  }
  std::filesystem::path dir_;
};

TEST_F(ElfLoaderTest, ParsesEntrySegmentsAndSymbols) {
  const std::string path = write("ok.elf", standard().build());
  const ElfImage img = load_elf(path);
  EXPECT_EQ(img.path, path);
  EXPECT_EQ(img.entry, 0x80000004u);
  EXPECT_EQ(img.flags, 1u);
  ASSERT_EQ(img.segments.size(), 2u);  // the non-PT_LOAD program header is not a segment
  EXPECT_EQ(img.segments[0].index, 0u);
  EXPECT_EQ(img.segments[0].paddr, 0x80000000u);
  EXPECT_EQ(img.segments[0].memsz, 16u);
  EXPECT_EQ(img.segments[0].filesz(), 16u);
  EXPECT_EQ(img.segments[0].flags, 5u);
  EXPECT_EQ(img.segments[0].bytes, standard().segs[0].data);
  EXPECT_EQ(img.segments[1].index, 2u);
  EXPECT_EQ(img.segments[1].paddr, 0x80001000u);
  EXPECT_EQ(img.segments[1].vaddr, 0x80001000u);
  EXPECT_EQ(img.segments[1].filesz(), 8u);
  EXPECT_EQ(img.segments[1].memsz, 32u);

  EXPECT_EQ(img.symbol("tohost"), 0x80001000u);
  EXPECT_EQ(img.symbol("fromhost"), 0x80001008u);
  EXPECT_EQ(img.symbol("main"), 0x80000000u);
  EXPECT_EQ(img.symbol("helper"), 0x80000008u);
  EXPECT_EQ(img.symbol("dup"), 0x22222222u);
  EXPECT_EQ(img.symbol("__global_pointer$"), 0x80001800u);
  EXPECT_EQ(img.symbol("nonexistent"), std::nullopt);
  EXPECT_EQ(img.symbol("undefined_ext"), std::nullopt);
  EXPECT_EQ(img.symbol("a_section"), std::nullopt);
  EXPECT_EQ(img.symbol("probe.c"), std::nullopt);
  ASSERT_NE(img.find_symbol("tohost"), nullptr);
  EXPECT_EQ(img.find_symbol("tohost")->size, 8u);
  EXPECT_EQ(img.find_symbol("main")->type, 2u);
  EXPECT_EQ(img.find_symbol("main")->binding, 1u);
  EXPECT_EQ(img.find_symbol("helper")->binding, 0u);
}

TEST_F(ElfLoaderTest, StrippedFileHasNoSymbols) {
  ElfBuilder e = standard();
  e.sections = false;
  const ElfImage img = load_elf(write("stripped.elf", e.build()));
  EXPECT_EQ(img.segments.size(), 2u);
  EXPECT_TRUE(img.symbols.empty());
  EXPECT_EQ(img.symbol("tohost"), std::nullopt);
}

TEST_F(ElfLoaderTest, ParseFromMemoryMatchesFile) {
  const std::vector<uint8_t> bytes = standard().build();
  const ElfImage a = parse_elf(bytes, "in-memory");
  const ElfImage b = load_elf(write("same.elf", bytes));
  EXPECT_EQ(a.path, "in-memory");
  EXPECT_EQ(a.entry, b.entry);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  EXPECT_EQ(a.segments[1].bytes, b.segments[1].bytes);
  EXPECT_EQ(a.symbols.size(), b.symbols.size());
}

TEST_F(ElfLoaderTest, PlacesSegmentsAndZeroFillsBss) {
  const ElfImage img = load_elf(write("ok.elf", standard().build()));
  std::vector<uint8_t> rom(0x1000, 0xaa), ram(0x2000, 0xaa);
  place_elf(img, {{0x00000000, 0x1000, rom.data(), "rom"}, {0x80000000, 0x2000, ram.data(), "ram"}});
  EXPECT_EQ(std::vector<uint8_t>(ram.begin(), ram.begin() + 16), standard().segs[0].data);
  EXPECT_EQ(ram[16], 0xaa);  // text has no bss
  const std::vector<uint8_t> data_seg(ram.begin() + 0x1000, ram.begin() + 0x1008);
  EXPECT_EQ(data_seg, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  for (size_t i = 0x1008; i < 0x1020; ++i) EXPECT_EQ(ram[i], 0) << "bss byte at 0x" << std::hex << i;
  EXPECT_EQ(ram[0x1020], 0xaa);  // just past the segment
  EXPECT_EQ(ram[0xfff], 0xaa);
  for (uint8_t b : rom) ASSERT_EQ(b, 0xaa);
}

TEST_F(ElfLoaderTest, SegmentFillingAWindowToItsEndFits) {
  const ElfImage img = load_elf(write("ok.elf", standard().build()));
  std::vector<uint8_t> text(16), data(32);
  place_elf(img, {{0x80001000, 32, data.data(), "data"}, {0x80000000, 16, text.data(), "text"}});
  EXPECT_EQ(text, standard().segs[0].data);
  EXPECT_EQ(data[7], 8);
  EXPECT_EQ(data[31], 0);
}

TEST_F(ElfLoaderTest, EmptySegmentIsIgnored) {
  ElfBuilder e = standard();
  Seg empty;
  empty.paddr = 0x10000000;  // outside every window, but memsz 0
  e.segs.push_back(empty);
  const ElfImage img = load_elf(write("empty_seg.elf", e.build()));
  ASSERT_EQ(img.segments.size(), 3u);
  std::vector<uint8_t> ram(0x2000);
  EXPECT_NO_THROW(place_elf(img, {{0x80000000, 0x2000, ram.data(), "ram"}}));
}

TEST_F(ElfLoaderTest, RefusesSegmentOutsideMemoryNamingIt) {
  const std::string path = write("ok.elf", standard().build());
  const ElfImage img = load_elf(path);
  std::vector<uint8_t> ram(0x1000, 0xaa);  // holds the text, not the data at 0x80001000
  try {
    place_elf(img, {{0x80000000, 0x1000, ram.data(), "ram"}, {0x10000000, 0x100, nullptr, "uart"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    for (const char* n : {"segment 1", "program header 2", "[0x80001000, 0x80001020)", "memory map",
                          "ram [0x80000000, 0x80001000)", "uart [0x10000000, 0x10000100)"})
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
  for (uint8_t b : ram) ASSERT_EQ(b, 0xaa) << "a refused image must leave memory untouched";
}

TEST_F(ElfLoaderTest, RefusesSegmentStraddlingTwoWindows) {
  const std::string path = write("ok.elf", standard().build());
  const ElfImage img = load_elf(path);
  std::vector<uint8_t> a(0x1010), b(0x1000);  // 0x80001000..0x80001020 crosses a -> b
  try {
    place_elf(img, {{0x80000000, 0x1010, a.data(), "lo"}, {0x80001010, 0x1000, b.data(), "hi"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("segment 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("one memory window"), std::string::npos) << msg;
  }
  try {
    place_elf(img, {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segment 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no memory windows"), std::string::npos) << e.what();
  }
}

TEST_F(ElfLoaderTest, RefusesMissingFileAndDirectory) {
  expect_refused((dir_ / "does_not_exist.elf").string(), {"cannot open", "No such file"});
  expect_refused(dir_.string(), {"directory"});
}

TEST_F(ElfLoaderTest, RefusesEmptyAndNonElf) {
  expect_refused(write("empty.elf", {}), {"empty"});
  expect_refused(write("text.elf", {'#', '!', '/', 'b', 'i', 'n', '/', 's', 'h', '\n'}),
                 {"not an ELF file", "bad magic 23 21 2f 62"});
  expect_refused(write("tiny.elf", {0x7f, 'E'}), {"truncated"});
}

TEST_F(ElfLoaderTest, RefusesTruncatedHeader) {
  std::vector<uint8_t> b = standard().build();
  b.resize(30);
  expect_refused(write("short.elf", b), {"truncated ELF header", "30 bytes", "52"});
  b.resize(10);
  expect_refused(write("shorter.elf", b), {"truncated ELF header"});
}

TEST_F(ElfLoaderTest, RefusesElf64BigEndianOtherMachinesAndNonExecutables) {
  ElfBuilder e = standard();
  e.cls = 2;
  expect_refused(write("elf64.elf", e.build()), {"ELF64"});
  e = standard();
  e.data = 2;
  expect_refused(write("be.elf", e.build()), {"big-endian"});
  e = standard();
  e.machine = 62;
  expect_refused(write("x86.elf", e.build()), {"not a RISC-V executable", "62 (x86-64)", "243"});
  e = standard();
  e.type = 1;
  expect_refused(write("obj.o", e.build()), {"not an executable", "ET_REL"});
  e.type = 3;
  expect_refused(write("pie.elf", e.build()), {"not an executable", "ET_DYN"});
}

TEST_F(ElfLoaderTest, RefusesTruncatedProgramHeaderTable) {
  Layout l;
  std::vector<uint8_t> b = standard().build(&l);
  b.resize(l.phoff + 40);  // the table needs 3 * 32 bytes
  expect_refused(write("phdr_cut.elf", b), {"truncated", "program header table"});
  b = standard().build(&l);
  put32(b, 28, 0x7ffffff0);  // e_phoff far past the end
  expect_refused(write("phoff.elf", b), {"truncated", "program header table"});
  b = standard().build(&l);
  put16(b, 42, 16);  // e_phentsize < 32
  expect_refused(write("phentsize.elf", b), {"program header entry size 16"});
}

TEST_F(ElfLoaderTest, RefusesTruncatedSegmentData) {
  Layout l;
  std::vector<uint8_t> b = standard().build(&l);
  put32(b, l.phoff + 2 * 32 + 4, static_cast<uint32_t>(b.size() - 4));  // data segment's p_offset
  expect_refused(write("seg_cut.elf", b), {"truncated", "segment data of program header 2"});
}

TEST_F(ElfLoaderTest, RefusesBadSegmentSizes) {
  Layout l;
  std::vector<uint8_t> b = standard().build(&l);
  put32(b, l.phoff + 20, 8);  // text memsz 8 < filesz 16
  expect_refused(write("filesz.elf", b), {"program header 0", "exceeds its memory size"});
  b = standard().build(&l);
  put32(b, l.phoff + 12, 0xfffffff8);  // text paddr: [0xfffffff8, +16) wraps
  expect_refused(write("wrap.elf", b), {"program header 0", "wraps around"});
}

TEST_F(ElfLoaderTest, RefusesTruncatedSectionAndSymbolTables) {
  Layout l;
  std::vector<uint8_t> b = standard().build(&l);
  b.resize(l.shoff + 50);  // 4 section headers need 160 bytes
  expect_refused(write("shdr_cut.elf", b), {"truncated", "section header table"});

  b = standard().build(&l);
  put32(b, l.shoff + 40 * Layout::kSymtabShdr + 20, 0x10000);  // .symtab sh_size past the end
  expect_refused(write("symtab_cut.elf", b), {"truncated", "symbol table (section 1)"});

  b = standard().build(&l);
  put32(b, l.shoff + 40 * Layout::kStrtabShdr + 16, static_cast<uint32_t>(b.size() - 2));  // .strtab offset
  expect_refused(write("strtab_cut.elf", b), {"truncated", "string table (section 2)"});

  b = standard().build(&l);
  put32(b, l.shoff + 40 * Layout::kSymtabShdr + 24, 9);  // sh_link to a section that does not exist
  expect_refused(write("link.elf", b), {"links to string table section 9"});

  b = standard().build(&l);
  put32(b, l.symtab_off + 16 * 1, 0x5000);  // symbol 1's name offset past the string table
  expect_refused(write("name.elf", b), {"symbol 1", "outside its string table"});

  b = standard().build(&l);
  b[l.strtab_off + l.strtab_size - 1] = 'x';  // the last name loses its NUL
  expect_refused(write("nul.elf", b), {"no NUL"});
}

TEST_F(ElfLoaderTest, RefusesOddEntryNoLoadableSegmentAndOverlaps) {
  ElfBuilder odd = standard();
  odd.entry = 0x80000005;
  expect_refused(write("odd.elf", odd.build()), {"entry point 0x80000005 is odd"});
  ElfBuilder none = standard();
  none.segs = {none.segs[1]};  // only the note
  expect_refused(write("none.elf", none.build()), {"no loadable segment"});
  ElfBuilder empty = standard();
  for (Seg& s : empty.segs) s.memsz = 0, s.data.clear();
  expect_refused(write("empty.elf", empty.build()), {"no loadable segment"});
  ElfBuilder overlap = standard();
  overlap.segs[2].paddr = 0x8000000c;  // data over the last 4 bytes of text
  expect_refused(write("overlap.elf", overlap.build()),
                 {"program headers 0 and 2 (PT_LOAD) overlap", "[0x80000000, 0x80000010)", "[0x8000000c, 0x8000002c)"});
}

TEST_F(ElfLoaderTest, RefusesEntryOutsideMemory) {
  ElfBuilder e = standard();
  e.entry = 0x10000000;
  const std::string path = write("entry.elf", e.build());
  const ElfImage img = load_elf(path);
  std::vector<uint8_t> ram(0x2000, 0xaa);
  try {
    place_elf(img, {{0x80000000, 0x2000, ram.data(), "ram"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("entry point 0x10000000 lies outside memory"), std::string::npos) << msg;
  }
  for (uint8_t b : ram) ASSERT_EQ(b, 0xaa) << "a refused image must leave memory untouched";
}

TEST_F(ElfLoaderTest, TohostMustBeAlignedAndInMemory) {
  std::vector<uint8_t> ram(0x2000);
  const std::vector<MemoryWindow> map = {{0x80000000, 0x2000, ram.data(), "ram"}};
  EXPECT_NO_THROW(check_tohost(load_elf(write("ok.elf", standard().build())), map));
  const auto with_tohost = [&](uint32_t at) {
    ElfBuilder e = standard();
    for (Sym& s : e.syms)
      if (s.name == "tohost") s.value = at;
    return load_elf(write("tohost.elf", e.build()));
  };
  for (uint32_t bad : {0x10000000u, 0x80001ffeu, 0x80002000u, 0x80000002u}) {
    const ElfImage img = with_tohost(bad);
    try {
      check_tohost(img, map);
      ADD_FAILURE() << "tohost at " << std::hex << bad << " accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(img.path + ": the tohost symbol", 0), 0u) << msg;
      EXPECT_TRUE(msg.find("outside memory") != std::string::npos || msg.find("not 4-byte aligned") != std::string::npos)
          << msg;
    }
  }
  EXPECT_NO_THROW(check_tohost(with_tohost(0x80001ffc), map));
  ElfBuilder stripped = standard();
  stripped.sections = false;
  EXPECT_NO_THROW(check_tohost(load_elf(write("stripped.elf", stripped.build())), map));
}

#ifdef ARBORIST_TEST_RV32_ELF
TEST_F(ElfLoaderTest, LoadsRealToolchainOutput) {
  const ElfImage img = load_elf(ARBORIST_TEST_RV32_ELF);
  ASSERT_FALSE(img.segments.empty());
  ASSERT_TRUE(img.symbol("_start"));
  EXPECT_EQ(img.entry, *img.symbol("_start"));
  ASSERT_TRUE(img.symbol("main"));
  ASSERT_TRUE(img.symbol("tohost"));
  ASSERT_TRUE(img.symbol("fromhost"));
  EXPECT_EQ(img.find_symbol("tohost")->size, 8u);
  EXPECT_EQ(*img.symbol("tohost") % 8, 0u);
  EXPECT_NE(*img.symbol("tohost"), *img.symbol("fromhost"));
  EXPECT_EQ(img.flags & 1u, 1u);  // RVC
  for (const ElfSegment& s : img.segments) EXPECT_GE(s.paddr, 0x80000000u) << "segment " << s.index;

  std::vector<uint8_t> ram(0x10000, 0xaa);
  place_elf(img, {{0x80000000, 0x10000, ram.data(), "ram"}});
  const uint32_t data = *img.symbol("probe_data") - 0x80000000;
  const uint32_t bss = *img.symbol("probe_bss") - 0x80000000;
  EXPECT_EQ(get32(&ram[data]), 0x11223344u);
  EXPECT_EQ(get32(&ram[data + 12]), 0xddeeff00u);
  for (uint32_t i = 0; i < 256; ++i) ASSERT_EQ(ram[bss + i], 0) << "bss byte " << i;
  EXPECT_NE(get32(&ram[img.entry - 0x80000000]), 0xaaaaaaaau);  // code was placed at the entry
  const uint32_t main_off = *img.symbol("main") - 0x80000000;
  EXPECT_LT(main_off, ram.size());
}
#endif

#ifdef ARBORIST_TEST_RV32_ELF_DEFAULT
// The plain "-nostdlib -Ttext=0x80000000" link makes the first PT_LOAD start one page below
// .text (it carries the ELF and program headers): a memory map starting at 0x80000000 must see
// that segment refused by name, not silently cut. Firmware links should use -Wl,-N or a linker
// script.
TEST_F(ElfLoaderTest, ToolchainDefaultLinkSegmentBelowTextIsNamed) {
  const ElfImage img = load_elf(ARBORIST_TEST_RV32_ELF_DEFAULT);
  ASSERT_FALSE(img.segments.empty());
  EXPECT_EQ(img.entry, *img.symbol("_start"));
  std::vector<uint8_t> ram(0x10000);
  const std::vector<MemoryWindow> map = {{0x80000000, 0x10000, ram.data(), "ram"}};
  if (img.segments[0].paddr < 0x80000000u) {
    try {
      place_elf(img, map);
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("segment 0"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(ARBORIST_TEST_RV32_ELF_DEFAULT), std::string::npos) << e.what();
    }
    std::vector<uint8_t> low(0x11000);
    EXPECT_NO_THROW(place_elf(img, {{0x7ffff000, 0x11000, low.data(), "ram"}}));
  } else {
    EXPECT_NO_THROW(place_elf(img, map));
  }
}
#endif

}  // namespace
}  // namespace arborist::vp
