// The binary32 library (rtl/lib/arborist_fp32_pkg.sv) as one combinational block, for its test
// against the host's float (fp32_lib_test.cpp).
module fp32_lib_tb (
    input  logic [31:0] a,
    input  logic [31:0] b,
    output logic [31:0] sum,
    output logic [31:0] prod,
    output logic        lt,
    output logic        eq,
    output logic        le,
    output logic [31:0] root  // sqrt(a)
);
  assign sum = arborist_fp32_pkg::fp32_add(a, b);
  assign prod = arborist_fp32_pkg::fp32_mul(a, b);
  assign lt = arborist_fp32_pkg::fp32_lt(a, b);
  assign eq = arborist_fp32_pkg::fp32_eq(a, b);
  assign le = arborist_fp32_pkg::fp32_le(a, b);
  assign root = arborist_fp32_pkg::fp32_sqrt(a);
endmodule
