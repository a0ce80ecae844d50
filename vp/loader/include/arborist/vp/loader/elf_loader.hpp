#pragma once
// ELF32 little-endian RISC-V executables (riscv-vp style): parse them with every offset and size
// checked against the file, then copy their PT_LOAD segments into the chip's memory windows.
//
// Every refusal is an arborist::InputError whose message is "<path>: <problem>".
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "arborist/workloads/error.hpp"

namespace arborist::vp {

// One PT_LOAD program header with its file bytes.
struct ElfSegment {
  unsigned index = 0;          // the program header's index in the file (as readelf -l counts)
  uint32_t paddr = 0;          // load (physical) address: where place_elf copies the segment
  uint32_t vaddr = 0;          // virtual address (equal to paddr for bare-metal links)
  uint32_t memsz = 0;          // bytes in memory; [filesz, memsz) is bss, zero-filled on placing
  uint32_t flags = 0;          // p_flags: PF_X = 1, PF_W = 2, PF_R = 4
  std::vector<uint8_t> bytes;  // the p_filesz bytes of the file image
  uint32_t filesz() const { return static_cast<uint32_t>(bytes.size()); }
};

struct ElfSymbol {
  uint32_t value = 0;
  uint32_t size = 0;
  uint8_t type = 0;     // STT_NOTYPE 0, STT_OBJECT 1, STT_FUNC 2
  uint8_t binding = 0;  // STB_LOCAL 0, STB_GLOBAL 1, STB_WEAK 2
};

struct ElfImage {
  std::string path;                  // the file it came from (named by every error)
  uint32_t entry = 0;                // e_entry
  uint32_t flags = 0;                // e_flags (EF_RISCV_RVC = 1, float ABI in bits 1..2)
  std::vector<ElfSegment> segments;  // the PT_LOAD segments, in program-header order
  // The defined symbols of .symtab by name (section and file symbols left out). When a name
  // occurs more than once, a global or weak definition wins over a local one, else the first.
  std::map<std::string, ElfSymbol> symbols;

  std::optional<uint32_t> symbol(const std::string& name) const;  // its value (address)
  const ElfSymbol* find_symbol(const std::string& name) const;     // nullptr if absent
};

// Reads and parses `path`. Throws InputError (naming the file and the problem) for a missing or
// unreadable file, a truncated file (ELF header, program header table, segment data, section
// header table, symbol or string table beyond the end), bad magic, ELF64, big-endian, a machine
// other than RISC-V (243), a type other than ET_EXEC, p_filesz > p_memsz, a segment that wraps
// around the 32-bit address space, an odd entry point, no PT_LOAD segment with memsz > 0, or two
// PT_LOAD segments whose load ranges overlap. A file without section headers (stripped) has no symbols.
ElfImage load_elf(const std::string& path);

// The same on bytes already in memory; `path` only names them in errors and in ElfImage::path.
ElfImage parse_elf(const std::vector<uint8_t>& bytes, const std::string& path);

// A memory of the chip as the loader sees it: `size` bytes at `data` answer addresses
// [base, base + size).
struct MemoryWindow {
  uint32_t base = 0;
  uint32_t size = 0;
  uint8_t* data = nullptr;
  std::string name;
};

// Copies every PT_LOAD segment with memsz > 0 into the window that holds all of
// [paddr, paddr + memsz) and zero-fills its bss. A segment that does not fit entirely inside one
// window is refused (InputError naming the file, the segment, its address range and the memory
// map) before anything is written, and so is an entry point outside every window. A window with
// data == nullptr that would receive a segment is a programming error (std::invalid_argument).
void place_elf(const ElfImage& image, const std::vector<MemoryWindow>& windows);

// The tohost word the core watches for the firmware's exit: when the image has a tohost symbol,
// it must be 4-byte aligned and its 4 bytes inside one window (else the exit store could never
// be seen and the run would not end). Throws InputError naming the file otherwise.
void check_tohost(const ElfImage& image, const std::vector<MemoryWindow>& windows);

// "rom [0x00000000, 0x00010000), ram [0x80000000, 0x80100000)": the map as errors print it.
std::string describe_memory_map(const std::vector<MemoryWindow>& windows);

}  // namespace arborist::vp
