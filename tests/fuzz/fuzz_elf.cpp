// libFuzzer target: the ELF loader (vp/loader/src/elf_loader.cpp): parse, place into a small
// memory map (ROM and RAM windows), check tohost. Invariants: a refusal is an InputError naming
// the file; an accepted image has only in-file segment bytes, no segment wrapping the address
// space, and placing writes only inside the windows (ASan guards the buffers).
#include <vector>

#include "arborist/vp/loader/elf_loader.hpp"
#include "fuzz_support.hpp"

using namespace arborist;
using namespace arborist::vp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "fuzz.elf";
  static std::vector<uint8_t> rom(64 * 1024), ram(256 * 1024);
  const std::vector<MemoryWindow> windows = {{0x00000000u, uint32_t(rom.size()), rom.data(), "rom"},
                                             {0x80000000u, uint32_t(ram.size()), ram.data(), "ram"}};
  ElfImage img;
  try {
    img = parse_elf(std::vector<uint8_t>(data, data + size), name);
  } catch (const InputError& e) {
    fuzz::check_refusal(e, name);
    return 0;
  }
  FUZZ_CHECK(img.path == name, "image path");
  FUZZ_CHECK((img.entry & 1u) == 0, "odd entry point accepted");
  bool loads = false;
  for (const ElfSegment& s : img.segments) {
    FUZZ_CHECK(s.filesz() <= s.memsz, "p_filesz > p_memsz accepted");
    FUZZ_CHECK(uint64_t(s.paddr) + s.memsz <= (uint64_t{1} << 32), "a segment wrapping the address space");
    loads = loads || s.memsz > 0;
  }
  FUZZ_CHECK(loads, "no PT_LOAD with memsz > 0 accepted");
  try {
    place_elf(img, windows);
    check_tohost(img, windows);
  } catch (const InputError& e) {
    fuzz::check_refusal(e, name);
  }
  (void)describe_memory_map(windows);
  return 0;
}
