// accel_probe: reads the accelerator's identification registers through the HAL, checks
// the magic value and the SCRATCH register, and prints the capabilities. Exit code 0 when
// the block answers as the register map says, 2 when ID is wrong, 3 when SCRATCH is.
#include <stdio.h>

#include "arborist/hal/accel.hpp"

using namespace arborist::hal;
namespace rm = arborist::regmap;

int main() {
  const uint32_t id = accel::read(rm::Reg::ID);
  const uint32_t version = accel::read(rm::Reg::VERSION);
  printf("accel_probe: ID=0x%08lx VERSION=%lu.%lu.%lu at 0x%08lx\n", static_cast<unsigned long>(id),
         static_cast<unsigned long>(rm::get<rm::field::VERSION_MAJOR>(version)),
         static_cast<unsigned long>(rm::get<rm::field::VERSION_MINOR>(version)),
         static_cast<unsigned long>(rm::get<rm::field::VERSION_PATCH>(version)),
         static_cast<unsigned long>(rm::ARBORIST_ACCEL_BASE));
  if (id != rm::ARBORIST_ACCEL_ID_VALUE) {
    printf("accel_probe: no ArboristAccel (expected ID 0x%08lx)\n", static_cast<unsigned long>(rm::ARBORIST_ACCEL_ID_VALUE));
    return 2;
  }
  printf("accel_probe: trees=%lu dims<=%lu lookahead<=%lu point memory=%lu B map memory=%lu B\n",
         static_cast<unsigned long>(accel::read_field<rm::field::CAPS_MAX_TREES>()),
         static_cast<unsigned long>(accel::read_field<rm::field::CAPS_MAX_DIMS>()),
         static_cast<unsigned long>(accel::read_field<rm::field::CAPS_MAX_LOOKAHEAD>()),
         static_cast<unsigned long>(accel::read(rm::Reg::POINT_MEM_BYTES)),
         static_cast<unsigned long>(accel::read(rm::Reg::MAP_MEM_BYTES)));
  const uint32_t st = accel::status();
  printf("accel_probe: STATUS=0x%08lx (%s)\n", static_cast<unsigned long>(st),
         rm::to_string(static_cast<rm::State>(rm::get<rm::field::STATUS_STATE>(st))));
  accel::write(rm::Reg::SCRATCH, 0x5A5AA5A5u);
  const uint32_t back = accel::read(rm::Reg::SCRATCH);
  accel::write(rm::Reg::SCRATCH, 0);
  if (back != 0x5A5AA5A5u) {
    printf("accel_probe: SCRATCH read back 0x%08lx\n", static_cast<unsigned long>(back));
    return 3;
  }
  return 0;
}
