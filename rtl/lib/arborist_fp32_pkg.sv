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

  // The index of the highest set bit of m (0 when m is 0).
  function automatic int fp_msb85(input logic [84:0] m);
    fp_msb85 = 0;
    for (int i = 0; i < 85; i++)
      if (m[i]) fp_msb85 = i;
  endfunction

  // m * 2^x rounded to nearest-even at the bit of weight 2^q (q > x): the rounded multiple of 2^q.
  function automatic logic [84:0] fp_round_at(input logic [84:0] m, input int x, input int q);
    logic [84:0] kept, rest;
    logic guard, sticky;
    int s;
    s = q - x;
    if (s > 84) begin
      fp_round_at = '0;  // below half of 2^q (the callers' m has at most 54 bits then)
    end else begin
      kept = m >> s;
      rest = m & ((85'd1 << s) - 85'd1);
      guard = rest[s-1];
      sticky = (rest & ((85'd1 << (s - 1)) - 85'd1)) != '0;
      fp_round_at = kept + {84'd0, guard && (sticky || kept[0])};
    end
  endfunction

  // The quantum p * 2^x rounds to at `bits` significant bits, nearest-even, never below 2^qmin
  // (subnormals): p * 2^x rounded is fp_round_at(p, x, q) * 2^q when q > x, else exact.
  function automatic int fp_quantum(input logic [84:0] p, input int x, input int bits, input int qmin);
    int q;
    q = fp_msb85(p) + x - (bits - 1);
    fp_quantum = q < qmin ? qmin : q;
  endfunction

  /* verilator lint_off UNUSEDSIGNAL */
  // float(n * w): the binary64 product of the unsigned n and the non-negative binary64 w, rounded
  // to binary64 and then to binary32 (both nearest-even), as the host computes
  // static_cast<float>(n * w); overflow gives +inf, subnormals are kept.
  function automatic logic [31:0] fp32_of_fp64_mul_u32(input logic [63:0] w, input logic [31:0] n);
    logic [84:0] m, p;
    int x, e, l, q, eb;
    if (w[62:52] == 11'h7ff) begin
      fp32_of_fp64_mul_u32 = 32'h7f800000;
    end else if (n == 32'd0 || w[62:0] == 63'd0) begin
      fp32_of_fp64_mul_u32 = 32'd0;
    end else begin
      // w = mant * 2^(e - 1075); the exact product p * 2^x.
      e = w[62:52] == 11'd0 ? 1 : {21'd0, w[62:52]};
      p = {32'd0, w[62:52] != 11'd0, w[51:0]} * {53'd0, n};
      x = e - 1075;
      q = fp_quantum(p, x, 53, -1074);  // rounded to binary64
      if (q > x) begin
        p = fp_round_at(p, x, q);
        x = q;
      end
      l = fp_msb85(p);
      if (l + x > 1023) begin
        fp32_of_fp64_mul_u32 = 32'h7f800000;  // binary64 overflow: +inf, and so in binary32
      end else begin
        q = fp_quantum(p, x, 24, -149);  // rounded to binary32
        if (q > x) begin
          p = fp_round_at(p, x, q);
          x = q;
        end
        l = fp_msb85(p);
        if (p == '0) begin
          fp32_of_fp64_mul_u32 = 32'd0;
        end else if (l + x > 127) begin
          fp32_of_fp64_mul_u32 = 32'h7f800000;
        end else if (l + x >= -126) begin
          // normal: the 23 bits below the leading one (p holds at most 24 significant bits)
          m = l >= 23 ? p >> (l - 23) : p << (23 - l);
          eb = l + x + 127;
          fp32_of_fp64_mul_u32 = {1'b0, eb[7:0], m[22:0]};
        end else begin
          m = p << (x + 149);  // subnormal: multiples of 2^-149 (x >= -149 here)
          fp32_of_fp64_mul_u32 = {9'd0, m[22:0]};
        end
      end
    end
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

endpackage
