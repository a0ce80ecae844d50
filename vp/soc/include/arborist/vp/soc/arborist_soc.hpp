#pragma once
// The virtual chip's platform: the RV32IMC host core, the TLM-2.0 bus, system RAM (a
// multi-bank SRAM model), the CLINT timer, the UART and the accelerator's register block with
// its interrupt line. The address map is the one of vp/regmap/platform.def, shared with the
// firmware's HAL and linker script.
#include <memory>
#include <string>

#include <systemc>

#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/platform/clint.hpp"
#include "arborist/vp/platform/router.hpp"
#include "arborist/vp/platform/uart.hpp"
#include "arborist/vp/accel/arborist_accel.hpp"
#include "arborist/vp/soc/core_runner.hpp"
#include "arborist/vp/common/params.hpp"

namespace arborist::vp {

// Declares every platform parameter (and the accelerator's accel.*) with its default, unit and
// description.
void declare_platform_params(ParamSet& p);

class ArboristSoc : public sc_core::sc_module {
 public:
  // uart_output, when not empty, replaces platform.uart.output (the front end's temporary file).
  ArboristSoc(sc_core::sc_module_name name, const ParamSet& params, const std::string& uart_output = "");

  Router bus;
  MultiBankSram ram;
  Clint clint;
  std::unique_ptr<Uart> uart;
  std::unique_ptr<ArboristAccel> accel;
  std::unique_ptr<CoreRunner> cpu;
  sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> accel_irq;  // the register block drives it from the CPU (W1C) and the control unit

  uint32_t ram_base() const { return ram_base_; }

 private:
  uint32_t ram_base_;
};

}  // namespace arborist::vp
