#pragma once
// The whole HAL.
#include "arborist/hal/accel.hpp"
#include "arborist/hal/clint.hpp"
#include "arborist/hal/csr.hpp"
#include "arborist/hal/htif.hpp"
#include "arborist/hal/irq.hpp"
#include "arborist/hal/mmio.hpp"
#include "arborist/hal/trap.hpp"
#include "arborist/hal/uart.hpp"
