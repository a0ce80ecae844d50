// The binary64 library (rtl/lib/arborist_fp64_pkg.sv) as one combinational block, for its test
// against the host's double (fp64_lib_test.cpp).
module fp64_lib_tb (
    input  logic [63:0] a,
    input  logic [63:0] b,
    input  logic [31:0] f,
    output logic [63:0] sum,
    output logic [63:0] diff,
    output logic [63:0] quot,
    output logic        lt,
    output logic        le,
    output logic        eq,
    output logic [63:0] of_fp32,
    output logic [63:0] of_i64,
    output logic [63:0] floor_i64
);
  assign sum = arborist_fp64_pkg::fp64_add(a, b);
  assign diff = arborist_fp64_pkg::fp64_sub(a, b);
  assign quot = arborist_fp64_pkg::fp64_div(a, b);
  assign lt = arborist_fp64_pkg::fp64_lt(a, b);
  assign le = arborist_fp64_pkg::fp64_le(a, b);
  assign eq = arborist_fp64_pkg::fp64_eq(a, b);
  assign of_fp32 = arborist_fp64_pkg::fp64_of_fp32(f);
  assign of_i64 = arborist_fp64_pkg::fp64_of_i64(a);
  assign floor_i64 = arborist_fp64_pkg::fp64_floor_i64(a);
endmodule
