#include "arborist/rtl/wave.hpp"

#include <memory>
#include <stdexcept>

// Verilator's copy of GTKWave's FST library (compiled into its FST writer, verilated_fst_c.cpp).
#include <gtkwave/fstapi.h>

namespace arborist::rtl {

WaveInfo read_fst(const std::string& path) {
  const std::unique_ptr<void, void (*)(void*)> fst(fstReaderOpen(path.c_str()), [](void* p) {
    if (p) fstReaderClose(p);
  });
  if (!fst) throw std::runtime_error(path + ": not a readable FST file");
  WaveInfo w;
  w.vars = fstReaderGetVarCount(fst.get());
  w.end_time = fstReaderGetEndTime(fst.get());
  std::vector<std::string> scopes;
  while (const fstHier* h = fstReaderIterateHier(fst.get())) {
    if (h->htyp == FST_HT_SCOPE) {
      scopes.emplace_back(h->u.scope.name);
    } else if (h->htyp == FST_HT_UPSCOPE) {
      if (!scopes.empty()) scopes.pop_back();
    } else if (h->htyp == FST_HT_VAR && scopes.size() == 2) {
      // "in_x [31:0]" (Verilator's name of a vector); "table[3] [31:0]" is an array element.
      std::string name = h->u.var.name;
      const size_t space = name.find(' ');
      const std::string base = name.substr(0, space);
      if (base.find('[') != std::string::npos || base.rfind("__", 0) == 0) continue;
      if (space != std::string::npos) name.erase(space, 1);
      w.signals.push_back({scopes[0] + "." + scopes[1] + "." + name, h->u.var.length});
    }
  }
  return w;
}

std::string gtkw_text(const std::string& dumpfile, const std::string& group, const std::vector<WaveSignal>& signals) {
  std::string s = "[*] GTKWave save file written by arborist-vp run --wave\n";
  s += "[dumpfile] \"" + dumpfile + "\"\n";
  s += "[timestart] 0\n";
  s += "@800200\n-" + group + "\n";                                                                  // a group, open
  for (const WaveSignal& sig : signals) s += (sig.bits == 1 ? "@28\n" : "@22\n") + sig.name + "\n";  // binary / hex
  s += "@1000200\n-" + group + "\n";                                                                 // the group's end
  return s;
}

}  // namespace arborist::rtl
