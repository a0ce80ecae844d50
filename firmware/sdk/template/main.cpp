// A firmware application on the Arborist SDK: checks that the accelerator answers, plans one
// path with an FMT query on a 16 x 16 grid whose wall at x = 8 has a gap at the top, and prints
// the path on the UART. Exit code 0 when a path was found, 1 otherwise.
#include <stdio.h>

#include "arborist/hal/accel.hpp"

using namespace arborist::hal;
namespace rm = arborist::regmap;

namespace {

constexpr uint32_t kW = 16, kH = 16, kMaxSamples = 64;
uint8_t g_map[kW * kH];  // one byte per cell, 0 free
float g_samples[kMaxSamples * 2];
// The result: header, then PATH_POINTS node ids, then PATH_POINTS * 2 floats (start to goal).
uint32_t g_result[rm::ARBORIST_RESULT_HEADER_BYTES / 4 + 3 * (kMaxSamples + 2)] __attribute__((aligned(8)));

// Samples on a lattice of free cells; returns their number.
uint32_t make_problem() {
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) g_map[y * kW + x] = (x == 8 && y < 12) ? 1 : 0;
  uint32_t n = 0;
  for (uint32_t j = 0; j < 8; ++j)
    for (uint32_t i = 0; i < 8 && n < kMaxSamples; ++i) {
      const float x = 0.75f + 2.0f * static_cast<float>(i), y = 0.75f + 2.0f * static_cast<float>(j);
      if (g_map[static_cast<uint32_t>(y) * kW + static_cast<uint32_t>(x)] != 0) continue;
      g_samples[2 * n] = x;
      g_samples[2 * n + 1] = y;
      ++n;
    }
  return n;
}

}  // namespace

int main() {
  if (!accel::present()) {
    printf("app: no ArboristAccel at 0x%08lx\n", static_cast<unsigned long>(rm::ARBORIST_ACCEL_BASE));
    return 1;
  }
  accel::Query q;
  q.variant = rm::Variant::FMT;
  q.num_trees = 1;
  q.num_samples = make_problem();
  q.dims = 2;
  q.radius = 3.0f;
  q.start[0] = 1.5f;
  q.start[1] = 1.5f;
  q.goal[0] = 14.5f;
  q.goal[1] = 1.5f;
  q.samples = g_samples;
  q.map = g_map;
  q.map_bytes = sizeof g_map;
  q.map_kind = rm::MapKind::GRID2D;
  q.map_dim[0] = kW;
  q.map_dim[1] = kH;
  q.result = g_result;
  q.result_bytes = sizeof g_result;
  accel::program(q);
  accel::start();
  const uint32_t st = accel::wait();
  if (rm::get<rm::field::STATUS_ERROR>(st)) {
    printf("app: accelerator error %s\n", rm::to_string(accel::error_code()));
    return 1;
  }
  if (!rm::get<rm::field::STATUS_FOUND>(st)) {
    printf("app: no path\n");
    return 1;
  }
  const uint32_t points = accel::read(rm::Reg::PATH_POINTS);
  const float* xy = reinterpret_cast<const float*>(g_result + rm::ARBORIST_RESULT_HEADER_BYTES / 4 + points);
  printf("app: path of %lu points, cost %.3f, %llu cycles:", static_cast<unsigned long>(points),
         static_cast<double>(accel::read_f32(rm::Reg::PATH_COST)),
         static_cast<unsigned long long>(accel::read64(rm::Reg::CYCLES_LO)));
  for (uint32_t k = 0; k < points; ++k)
    printf(" (%.2f, %.2f)", static_cast<double>(xy[2 * k]), static_cast<double>(xy[2 * k + 1]));
  printf("\n");
  return 0;
}
