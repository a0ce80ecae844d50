// _exit for the UART runtime: picolibc's exit() (and start.S after main) ends here. The run
// ends with one store of (code << 1) | 1 to tohost (see arborist/hal/htif.hpp).
#include "arborist/hal/htif.hpp"

extern "C" [[noreturn]] void _exit(int code) { arborist::hal::htif::exit(code); }
