// Architectural constants of the host core (RV32IMC, machine and user mode): CSR numbers,
// trap causes, mip/mie bits, mstatus fields, semihosting operation numbers. Plain constants,
// shared by the core, its runners (SystemC, GDB) and the tests.
#pragma once

#include <cstdint>

namespace arborist::vp {

namespace csr {
// Machine information (read-only).
inline constexpr uint16_t mvendorid = 0xF11;
inline constexpr uint16_t marchid = 0xF12;
inline constexpr uint16_t mimpid = 0xF13;
inline constexpr uint16_t mhartid = 0xF14;
inline constexpr uint16_t mconfigptr = 0xF15;
// Machine trap setup.
inline constexpr uint16_t mstatus = 0x300;
inline constexpr uint16_t misa = 0x301;
inline constexpr uint16_t mie = 0x304;
inline constexpr uint16_t mtvec = 0x305;
inline constexpr uint16_t mcounteren = 0x306;
inline constexpr uint16_t menvcfg = 0x30A;
inline constexpr uint16_t mstatush = 0x310;
inline constexpr uint16_t menvcfgh = 0x31A;
inline constexpr uint16_t mcountinhibit = 0x320;
inline constexpr uint16_t mhpmevent3 = 0x323;   // .. mhpmevent31 = 0x33F
// Machine trap handling.
inline constexpr uint16_t mscratch = 0x340;
inline constexpr uint16_t mepc = 0x341;
inline constexpr uint16_t mcause = 0x342;
inline constexpr uint16_t mtval = 0x343;
inline constexpr uint16_t mip = 0x344;
// Physical memory protection (no entries implemented: read-only zero).
inline constexpr uint16_t pmpcfg0 = 0x3A0;      // .. pmpcfg15 = 0x3AF
inline constexpr uint16_t pmpaddr0 = 0x3B0;     // .. pmpaddr63 = 0x3EF
// Machine counters.
inline constexpr uint16_t mcycle = 0xB00;
inline constexpr uint16_t minstret = 0xB02;
inline constexpr uint16_t mhpmcounter3 = 0xB03; // .. 0xB1F, read-only zero
inline constexpr uint16_t mcycleh = 0xB80;
inline constexpr uint16_t minstreth = 0xB82;
inline constexpr uint16_t mhpmcounter3h = 0xB83;
// User counters (read-only shadows; U-mode needs the mcounteren bit).
inline constexpr uint16_t cycle = 0xC00;
inline constexpr uint16_t time = 0xC01;         // absent by design (illegal instruction): mtime lives in the CLINT
inline constexpr uint16_t instret = 0xC02;
inline constexpr uint16_t hpmcounter3 = 0xC03;
inline constexpr uint16_t cycleh = 0xC80;
inline constexpr uint16_t timeh = 0xC81;        // absent by design (illegal instruction)
inline constexpr uint16_t instreth = 0xC82;
inline constexpr uint16_t hpmcounter3h = 0xC83;
}  // namespace csr

// mcause values of the synchronous exceptions.
namespace cause {
inline constexpr uint32_t instruction_misaligned = 0;
inline constexpr uint32_t instruction_access_fault = 1;
inline constexpr uint32_t illegal_instruction = 2;
inline constexpr uint32_t breakpoint = 3;
inline constexpr uint32_t load_misaligned = 4;
inline constexpr uint32_t load_access_fault = 5;
inline constexpr uint32_t store_misaligned = 6;
inline constexpr uint32_t store_access_fault = 7;
inline constexpr uint32_t ecall_from_u = 8;
inline constexpr uint32_t ecall_from_m = 11;
// Interrupts: mcause = interrupt_bit | code.
inline constexpr uint32_t interrupt_bit = 0x80000000u;
inline constexpr uint32_t machine_software_interrupt = 3;
inline constexpr uint32_t machine_timer_interrupt = 7;
inline constexpr uint32_t machine_external_interrupt = 11;
}  // namespace cause

// Bit positions in mip / mie (the arguments of Rv32Core::set_irq).
namespace irq {
inline constexpr unsigned msip = 3;
inline constexpr unsigned mtip = 7;
inline constexpr unsigned meip = 11;
}  // namespace irq

namespace mstatus_bits {
inline constexpr uint32_t mie = 1u << 3;
inline constexpr uint32_t mpie = 1u << 7;
inline constexpr unsigned mpp_shift = 11;
inline constexpr uint32_t mpp = 3u << mpp_shift;
inline constexpr uint32_t mprv = 1u << 17;
inline constexpr uint32_t tw = 1u << 21;
}  // namespace mstatus_bits

// misa of this core: MXL = 1 (RV32), extensions I, M, C, U.
inline constexpr uint32_t rv32_misa = 0x40101104u;

// Arm semihosting operation numbers (a0) served by the core.
namespace semihost {
inline constexpr uint32_t sys_open = 0x01;
inline constexpr uint32_t sys_close = 0x02;
inline constexpr uint32_t sys_writec = 0x03;
inline constexpr uint32_t sys_write0 = 0x04;
inline constexpr uint32_t sys_write = 0x05;
inline constexpr uint32_t sys_read = 0x06;
inline constexpr uint32_t sys_readc = 0x07;
inline constexpr uint32_t sys_iserror = 0x08;
inline constexpr uint32_t sys_istty = 0x09;
inline constexpr uint32_t sys_seek = 0x0A;
inline constexpr uint32_t sys_flen = 0x0C;
inline constexpr uint32_t sys_errno = 0x13;
inline constexpr uint32_t sys_get_cmdline = 0x15;
inline constexpr uint32_t sys_exit = 0x18;
inline constexpr uint32_t sys_exit_extended = 0x20;
inline constexpr uint32_t adp_stopped_application_exit = 0x20026;
}  // namespace semihost

}  // namespace arborist::vp
