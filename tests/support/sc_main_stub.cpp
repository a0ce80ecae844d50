// For test programs that start in gtest's main but link SystemC (through a library of ours):
// libsystemc.so refers to sc_main, which they never call. Weak, so that a test that defines
// its own sc_main keeps it.
extern "C" __attribute__((weak)) int sc_main(int, char**) { return 1; }
