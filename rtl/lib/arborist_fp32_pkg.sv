// binary32 helpers of the accelerator's datapaths, bit-exact with the host's float for finite,
// NaN-free operands (the chip never produces a NaN: costs and coordinates are finite).
package arborist_fp32_pkg;

  // a == b as IEEE compares them: +0 equals -0.
  function automatic logic fp32_eq(input logic [31:0] a, input logic [31:0] b);
    fp32_eq = a == b || (a[30:0] == 31'd0 && b[30:0] == 31'd0);
  endfunction

  // a < b as IEEE compares them (sign-magnitude order; +0 and -0 equal).
  function automatic logic fp32_lt(input logic [31:0] a, input logic [31:0] b);
    if (fp32_eq(a, b)) fp32_lt = 1'b0;
    else if (a[31] != b[31]) fp32_lt = a[31];     // the negative one is lower
    else if (!a[31]) fp32_lt = a[30:0] < b[30:0]; // both positive: magnitude order
    else fp32_lt = a[30:0] > b[30:0];             // both negative: reversed
  endfunction

endpackage
