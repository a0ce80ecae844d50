// ELF32 little-endian RISC-V executables: a bounds-checked parser and the placing into memory.
// Every field is read byte by byte (little-endian) from the file image, never through a cast
// of the buffer, and every range is checked in 64-bit arithmetic before it is touched.
#include "arborist/vp/loader/elf_loader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace arborist::vp {
namespace {

// ELF constants (from the System V ABI and the RISC-V psABI).
constexpr size_t kEhdrSize = 52;   // sizeof(Elf32_Ehdr)
constexpr size_t kPhdrSize = 32;   // sizeof(Elf32_Phdr)
constexpr size_t kShdrSize = 40;   // sizeof(Elf32_Shdr)
constexpr size_t kSymSize = 16;    // sizeof(Elf32_Sym)
constexpr uint8_t kClass32 = 1, kClass64 = 2;
constexpr uint8_t kDataLsb = 1, kDataMsb = 2;
constexpr uint16_t kEtRel = 1, kEtExec = 2, kEtDyn = 3, kEtCore = 4;
constexpr uint16_t kEmRiscv = 243;
constexpr uint32_t kPtLoad = 1;
constexpr uint32_t kShtSymtab = 2, kShtStrtab = 3, kShtNobits = 8;
constexpr uint16_t kShnUndef = 0;
constexpr uint16_t kPnXnum = 0xffff;
constexpr uint8_t kSttSection = 3, kSttFile = 4;
constexpr uint8_t kStbLocal = 0;

std::string hex32(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%08llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string range(uint64_t lo, uint64_t hi) { return "[" + hex32(lo) + ", " + hex32(hi) + ")"; }

const char* machine_name(uint16_t m) {
  switch (m) {
    case 0: return "none";
    case 3: return "x86";
    case 8: return "MIPS";
    case 20: return "PowerPC";
    case 21: return "PowerPC64";
    case 40: return "ARM";
    case 62: return "x86-64";
    case 183: return "AArch64";
    case 243: return "RISC-V";
    case 258: return "LoongArch";
    default: return "unknown";
  }
}

const char* type_name(uint16_t t) {
  switch (t) {
    case 0: return "ET_NONE, no file type";
    case kEtRel: return "ET_REL, a relocatable object: link it first";
    case kEtExec: return "ET_EXEC";
    case kEtDyn: return "ET_DYN, a shared object or position-independent executable";
    case kEtCore: return "ET_CORE, a core dump";
    default: return "unknown";
  }
}

class Reader {
 public:
  Reader(const std::vector<uint8_t>& bytes, const std::string& path) : b_(bytes), path_(path) {}

  uint64_t size() const { return b_.size(); }
  uint8_t u8(uint64_t off) const { return b_[off]; }
  uint16_t u16(uint64_t off) const { return static_cast<uint16_t>(b_[off] | (b_[off + 1] << 8)); }
  uint32_t u32(uint64_t off) const {
    return static_cast<uint32_t>(b_[off]) | (static_cast<uint32_t>(b_[off + 1]) << 8) |
           (static_cast<uint32_t>(b_[off + 2]) << 16) | (static_cast<uint32_t>(b_[off + 3]) << 24);
  }
  // Refuses [off, off + len) unless it lies inside the file.
  void need(uint64_t off, uint64_t len, const std::string& what) const {
    if (off > b_.size() || len > b_.size() - off) {
      fail("truncated: " + what + " at file offset " + range(off, off + len) +
           " extends beyond the end of the file (" + std::to_string(b_.size()) + " bytes)");
    }
  }
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, problem); }
  const uint8_t* data() const { return b_.data(); }

 private:
  const std::vector<uint8_t>& b_;
  const std::string& path_;
};

struct Section {
  uint32_t type = 0, offset = 0, size = 0, link = 0, entsize = 0;
};

void check_ident(const Reader& r) {
  static const uint8_t kMagic[4] = {0x7f, 'E', 'L', 'F'};
  if (r.size() == 0) r.fail("empty file, not an ELF executable");
  const uint64_t n = std::min<uint64_t>(r.size(), 4);
  for (uint64_t i = 0; i < n; ++i) {
    if (r.u8(i) != kMagic[i]) {
      std::string got;
      for (uint64_t k = 0; k < n; ++k) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "%s%02x", k ? " " : "", r.u8(k));
        got += buf;
      }
      r.fail("not an ELF file (bad magic " + got + "; an ELF file starts with 7f 45 4c 46, \"\\x7fELF\")");
    }
  }
  if (r.size() < 16) {
    r.fail("truncated ELF header: the file is " + std::to_string(r.size()) +
           " bytes, the ELF32 header needs " + std::to_string(kEhdrSize));
  }
  const uint8_t cls = r.u8(4), data = r.u8(5);
  if (cls == kClass64) r.fail("ELF64 (EI_CLASS 2): only ELF32 (RV32) executables are supported");
  if (cls != kClass32) r.fail("invalid ELF class " + std::to_string(cls) + " (expected 1, ELF32)");
  if (data == kDataMsb) r.fail("big-endian ELF (EI_DATA 2): only little-endian RISC-V executables are supported");
  if (data != kDataLsb) r.fail("invalid ELF data encoding " + std::to_string(data) + " (expected 1, little-endian)");
  if (r.size() < kEhdrSize) {
    r.fail("truncated ELF header: the file is " + std::to_string(r.size()) +
           " bytes, the ELF32 header needs " + std::to_string(kEhdrSize));
  }
}

void read_symbols(const Reader& r, const std::vector<Section>& sections, ElfImage& image) {
  for (size_t si = 0; si < sections.size(); ++si) {
    const Section& sym = sections[si];
    if (sym.type != kShtSymtab) continue;
    const std::string what = "symbol table (section " + std::to_string(si) + ")";
    r.need(sym.offset, sym.size, what);
    if (sym.entsize < kSymSize) {
      r.fail(what + " has entry size " + std::to_string(sym.entsize) + ", smaller than " +
             std::to_string(kSymSize));
    }
    if (sym.link == 0 || sym.link >= sections.size()) {
      r.fail(what + " links to string table section " + std::to_string(sym.link) + ", but the file has " +
             std::to_string(sections.size()) + " sections");
    }
    const Section& str = sections[sym.link];
    const std::string str_what = "string table (section " + std::to_string(sym.link) + ") of the " + what;
    if (str.type != kShtStrtab) r.fail(str_what + " is not a string table (type " + std::to_string(str.type) + ")");
    r.need(str.offset, str.size, str_what);

    const uint64_t count = sym.size / sym.entsize;
    for (uint64_t k = 1; k < count; ++k) {  // entry 0 is the null symbol
      const uint64_t e = sym.offset + k * sym.entsize;
      const uint32_t name = r.u32(e);
      ElfSymbol s;
      s.value = r.u32(e + 4);
      s.size = r.u32(e + 8);
      const uint8_t info = r.u8(e + 12);
      s.type = info & 0xf;
      s.binding = info >> 4;
      const uint16_t shndx = r.u16(e + 14);
      if (name == 0 || shndx == kShnUndef || s.type == kSttSection || s.type == kSttFile) continue;
      if (name >= str.size) {
        r.fail("symbol " + std::to_string(k) + " of the " + what + " has name offset " + hex32(name) +
               ", outside its string table (section " + std::to_string(sym.link) + ", " +
               std::to_string(str.size) + " bytes)");
      }
      const char* begin = reinterpret_cast<const char*>(r.data()) + str.offset + name;
      const void* nul = std::memchr(begin, 0, str.size - name);
      if (!nul) {
        r.fail("symbol " + std::to_string(k) + " of the " + what +
               " has a name that runs past the end of its string table (no NUL)");
      }
      std::string key(begin, static_cast<const char*>(nul));
      auto it = image.symbols.find(key);
      if (it == image.symbols.end()) {
        image.symbols.emplace(std::move(key), s);
      } else if (it->second.binding == kStbLocal && s.binding != kStbLocal) {
        it->second = s;
      }
    }
    return;  // an ELF file has at most one SHT_SYMTAB
  }
}

}  // namespace

std::optional<uint32_t> ElfImage::symbol(const std::string& name) const {
  auto it = symbols.find(name);
  if (it == symbols.end()) return std::nullopt;
  return it->second.value;
}

const ElfSymbol* ElfImage::find_symbol(const std::string& name) const {
  auto it = symbols.find(name);
  return it == symbols.end() ? nullptr : &it->second;
}

ElfImage parse_elf(const std::vector<uint8_t>& bytes, const std::string& path) {
  const Reader r(bytes, path);
  check_ident(r);

  const uint16_t type = r.u16(16), machine = r.u16(18);
  if (machine != kEmRiscv) {
    r.fail("not a RISC-V executable: e_machine is " + std::to_string(machine) + " (" + machine_name(machine) +
           "), expected 243 (RISC-V)");
  }
  if (type != kEtExec) {
    r.fail("not an executable: e_type is " + std::to_string(type) + " (" + type_name(type) +
           "), expected 2 (ET_EXEC)");
  }

  ElfImage image;
  image.path = path;
  image.entry = r.u32(24);
  image.flags = r.u32(36);
  const uint32_t phoff = r.u32(28), shoff = r.u32(32);
  const uint16_t phentsize = r.u16(42), shentsize = r.u16(46);
  uint64_t phnum = r.u16(44), shnum = r.u16(48);

  // Section headers first: extended numbering keeps the real counts in section 0.
  if (shoff != 0 && shentsize < kShdrSize) {
    r.fail("section header entry size " + std::to_string(shentsize) + " is smaller than " +
           std::to_string(kShdrSize));
  }
  if (shoff != 0) {
    if (shnum == 0 || phnum == kPnXnum) {
      r.need(shoff, kShdrSize, "section header 0 (extended numbering)");
      if (shnum == 0) shnum = r.u32(shoff + 20);        // sh_size of section 0
      if (phnum == kPnXnum) phnum = r.u32(shoff + 28);  // sh_info of section 0
    }
  } else {
    shnum = 0;
  }

  if (phnum > 0) {
    if (phentsize < kPhdrSize) {
      r.fail("program header entry size " + std::to_string(phentsize) + " is smaller than " +
             std::to_string(kPhdrSize));
    }
    r.need(phoff, phnum * phentsize,
           "program header table (" + std::to_string(phnum) + " entries of " + std::to_string(phentsize) + " bytes)");
  }
  for (uint64_t i = 0; i < phnum; ++i) {
    const uint64_t p = phoff + i * phentsize;
    if (r.u32(p) != kPtLoad) continue;
    ElfSegment seg;
    seg.index = static_cast<unsigned>(i);
    const uint32_t offset = r.u32(p + 4);
    seg.vaddr = r.u32(p + 8);
    seg.paddr = r.u32(p + 12);
    const uint32_t filesz = r.u32(p + 16);
    seg.memsz = r.u32(p + 20);
    seg.flags = r.u32(p + 24);
    const std::string what = "program header " + std::to_string(i) + " (PT_LOAD)";
    if (filesz > seg.memsz) {
      r.fail(what + ": file size " + hex32(filesz) + " exceeds its memory size " + hex32(seg.memsz));
    }
    if (static_cast<uint64_t>(seg.paddr) + seg.memsz > (uint64_t{1} << 32)) {
      r.fail(what + ": " + range(seg.paddr, static_cast<uint64_t>(seg.paddr) + seg.memsz) +
             " wraps around the 32-bit address space");
    }
    if (filesz > 0) {
      r.need(offset, filesz, "segment data of " + what);
      seg.bytes.assign(bytes.begin() + offset, bytes.begin() + offset + filesz);
    }
    image.segments.push_back(std::move(seg));
  }

  // What the core would fault on at run time is refused here: an entry it cannot fetch, nothing
  // to run, or two segments that write the same bytes.
  if (image.entry & 1) r.fail("the entry point " + hex32(image.entry) + " is odd (instructions are 2-byte aligned)");
  std::vector<const ElfSegment*> loaded;
  for (const ElfSegment& s : image.segments)
    if (s.memsz > 0) loaded.push_back(&s);
  if (loaded.empty()) r.fail("no loadable segment (no PT_LOAD program header with a memory size above 0)");
  for (size_t a = 0; a < loaded.size(); ++a)
    for (size_t b = a + 1; b < loaded.size(); ++b) {
      const uint64_t alo = loaded[a]->paddr, ahi = alo + loaded[a]->memsz;
      const uint64_t blo = loaded[b]->paddr, bhi = blo + loaded[b]->memsz;
      if (alo < bhi && blo < ahi) {
        r.fail("program headers " + std::to_string(loaded[a]->index) + " and " + std::to_string(loaded[b]->index) +
               " (PT_LOAD) overlap: " + range(alo, ahi) + " and " + range(blo, bhi));
      }
    }

  if (shnum > 0) {
    r.need(shoff, shnum * shentsize,
           "section header table (" + std::to_string(shnum) + " entries of " + std::to_string(shentsize) + " bytes)");
    std::vector<Section> sections(shnum);
    for (uint64_t i = 0; i < shnum; ++i) {
      const uint64_t s = shoff + i * shentsize;
      sections[i].type = r.u32(s + 4);
      sections[i].offset = r.u32(s + 16);
      sections[i].size = r.u32(s + 20);
      sections[i].link = r.u32(s + 24);
      sections[i].entsize = r.u32(s + 36);
      if (sections[i].type == kShtNobits) sections[i].size = 0;
    }
    read_symbols(r, sections, image);
  }
  return image;
}

ElfImage load_elf(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not an ELF executable");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(path, std::string("cannot open the ELF file: ") +
                               (err ? std::strerror(err) : "No such file or directory"));
  }
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  return parse_elf(bytes, path);
}

std::string describe_memory_map(const std::vector<MemoryWindow>& windows) {
  if (windows.empty()) return "(no memory windows)";
  std::string out;
  for (const MemoryWindow& w : windows) {
    if (!out.empty()) out += ", ";
    out += (w.name.empty() ? std::string("(unnamed)") : w.name) + " " +
           range(w.base, static_cast<uint64_t>(w.base) + w.size);
  }
  return out;
}

void place_elf(const ElfImage& image, const std::vector<MemoryWindow>& windows) {
  // Check every segment first, so that a refused image leaves the memories untouched.
  std::vector<const MemoryWindow*> dest(image.segments.size(), nullptr);
  for (size_t k = 0; k < image.segments.size(); ++k) {
    const ElfSegment& s = image.segments[k];
    if (s.memsz == 0) continue;
    const uint64_t lo = s.paddr, hi = lo + s.memsz;
    const std::string what = "PT_LOAD segment " + std::to_string(k) + " (program header " +
                             std::to_string(s.index) + ") at " + range(lo, hi) + ", " +
                             std::to_string(s.memsz) + " bytes";
    if (s.bytes.size() > s.memsz) {
      throw InputError(image.path, what + ": file size " + std::to_string(s.bytes.size()) + " exceeds its memory size");
    }
    for (const MemoryWindow& w : windows) {
      if (lo >= w.base && hi <= static_cast<uint64_t>(w.base) + w.size) {
        dest[k] = &w;
        break;
      }
    }
    if (!dest[k]) {
      throw InputError(image.path, what + ", does not fit entirely inside one memory window; memory map: " +
                                       describe_memory_map(windows));
    }
    if (!dest[k]->data) {
      throw std::invalid_argument("place_elf: memory window '" + dest[k]->name + "' " +
                                  range(dest[k]->base, static_cast<uint64_t>(dest[k]->base) + dest[k]->size) +
                                  " has no backing storage (data == nullptr)");
    }
  }
  bool entry_mapped = false;
  for (const MemoryWindow& w : windows)
    entry_mapped = entry_mapped || (image.entry >= w.base && image.entry - w.base < w.size);
  if (!entry_mapped) {
    throw InputError(image.path, "the entry point " + hex32(image.entry) + " lies outside memory; memory map: " +
                                     describe_memory_map(windows));
  }
  for (size_t k = 0; k < image.segments.size(); ++k) {
    if (!dest[k]) continue;
    const ElfSegment& s = image.segments[k];
    uint8_t* at = dest[k]->data + (s.paddr - dest[k]->base);
    if (!s.bytes.empty()) std::memcpy(at, s.bytes.data(), s.bytes.size());
    std::memset(at + s.bytes.size(), 0, s.memsz - s.bytes.size());
  }
}

void check_tohost(const ElfImage& image, const std::vector<MemoryWindow>& windows) {
  const auto addr = image.symbol("tohost");
  if (!addr) return;
  if (*addr % 4 != 0) {
    throw InputError(image.path, "the tohost symbol at " + hex32(*addr) +
                                     " is not 4-byte aligned: the firmware's exit store would never be seen");
  }
  for (const MemoryWindow& w : windows)
    if (*addr >= w.base && static_cast<uint64_t>(*addr) + 4 <= static_cast<uint64_t>(w.base) + w.size) return;
  throw InputError(image.path, "the tohost symbol at " + hex32(*addr) +
                                   " lies outside memory, so the firmware's exit could never be seen; memory map: " +
                                   describe_memory_map(windows));
}

}  // namespace arborist::vp
