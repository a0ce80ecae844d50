// binary32 helpers of the accelerator's datapaths, bit-exact with the host's float for finite,
// NaN-free operands (the chip never produces a NaN: costs and coordinates are finite).
package arborist_fp32_pkg;

  // ---- binary32 add and multiply (the Min-Connect Unit's datapath) ----------------------------
  // IEEE 754 binary32 with round to nearest even, subnormal operands and results, infinities
  // and overflow to infinity: what the host's float gives in the default FP environment. A NaN
  // operand gives a quiet NaN (the first NaN operand quieted), inf - inf and 0 * inf the default
  // NaN 0xFFC00000 (x86's); the chip never makes one, and tests compare NaNs as NaNs only.

  /* verilator lint_off UNUSEDSIGNAL */  // the sign bit
  function automatic logic fp32_is_nan(input logic [31:0] a);
    fp32_is_nan = a[30:23] == 8'hFF && a[22:0] != 23'd0;
  endfunction

  function automatic logic fp32_is_inf(input logic [31:0] a);
    fp32_is_inf = a[30:23] == 8'hFF && a[22:0] == 23'd0;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // The result of an operation with a NaN operand.
  function automatic logic [31:0] fp32_nan_of(input logic [31:0] a, input logic [31:0] b);
    if (fp32_is_nan(a)) fp32_nan_of = a | 32'h0040_0000;
    else if (fp32_is_nan(b)) fp32_nan_of = b | 32'h0040_0000;
    else fp32_nan_of = 32'hFFC0_0000;
  endfunction

  // Shifts m right by d places (capped at 27), the bits shifted out ORed into bit 0 (sticky).
  function automatic logic [26:0] fp32_shr_sticky(input logic [26:0] m, input logic [9:0] d);
    logic [53:0] s;
    s = {m, 27'd0} >> (d > 10'd27 ? 10'd27 : d);
    fp32_shr_sticky = {s[53:28], s[27] | (|s[26:0])};
  endfunction

  // Rounds m to nearest even and packs it: m[26:3] the significand (m[26] the hidden bit, 0 only
  // for a subnormal, at e == 1), m[2] the guard bit, m[1:0] round and sticky; e the biased
  // exponent (>= 1). A rounding carry raises the exponent; e >= 255 is an infinity.
  function automatic logic [31:0] fp32_round(input logic s, input logic [9:0] e, input logic [26:0] m);
    logic [24:0] r;
    logic [9:0] eo;
    r = {1'b0, m[26:3]} + {24'd0, m[2] & (m[3] | m[1] | m[0])};
    eo = e + {9'd0, r[24]};
    if (r[24]) r = r >> 1;
    if (eo >= 10'd255) fp32_round = {s, 8'hFF, 23'd0};
    else fp32_round = {s, r[23] ? eo[7:0] : 8'd0, r[22:0]};
  endfunction

  // Leading zeros of a left-aligned value (64 for zero): a binary search, halving the window
  // each step (the usual leading-zero counter, and few operations for a simulator).
  function automatic logic [9:0] fp32_lzc64(input logic [63:0] v);
    logic [63:0] t;
    logic [9:0] z;
    t = v;
    z = 10'd0;
    if (t[63:32] == 32'd0) begin z = z + 10'd32; t = t << 32; end
    if (t[63:48] == 16'd0) begin z = z + 10'd16; t = t << 16; end
    if (t[63:56] == 8'd0) begin z = z + 10'd8; t = t << 8; end
    if (t[63:60] == 4'd0) begin z = z + 10'd4; t = t << 4; end
    if (t[63:62] == 2'd0) begin z = z + 10'd2; t = t << 2; end
    if (!t[63]) z = z + 10'd1;
    fp32_lzc64 = v == 64'd0 ? 10'd64 : z;
  endfunction

  // a + b.
  function automatic logic [31:0] fp32_add(input logic [31:0] a, input logic [31:0] b);
    logic [31:0] x, y;       // |x| >= |y|
    logic [26:0] mx, my, n;  // significands with the hidden bit and three guard bits
    logic [27:0] sum;
    logic [9:0] ex, ey, e, lz, sh;
    // |a| >= |b| as magnitudes (NaN-free: the NaN cases are decided first).
    x = a[30:0] >= b[30:0] ? a : b;
    y = a[30:0] >= b[30:0] ? b : a;
    ex = {2'b00, x[30:23] == 8'd0 ? 8'd1 : x[30:23]};
    ey = {2'b00, y[30:23] == 8'd0 ? 8'd1 : y[30:23]};
    mx = {x[30:23] != 8'd0, x[22:0], 3'b000};
    my = fp32_shr_sticky({y[30:23] != 8'd0, y[22:0], 3'b000}, ex - ey);
    sum = x[31] == y[31] ? {1'b0, mx} + {1'b0, my} : {1'b0, mx} - {1'b0, my};
    if (sum[27]) begin
      n = {sum[27:2], sum[1] | sum[0]};
      e = ex + 10'd1;
    end else begin
      // Normalise left, down to the smallest exponent (a subnormal stays one).
      n = sum[26:0];
      lz = n == 27'd0 ? 10'd27 : fp32_lzc64({n, 37'd0});
      sh = lz < ex - 10'd1 ? lz : ex - 10'd1;
      n = n << sh;
      e = ex - sh;
    end
    if (fp32_is_nan(a) || fp32_is_nan(b)) fp32_add = fp32_nan_of(a, b);
    else if (fp32_is_inf(a) && fp32_is_inf(b)) fp32_add = a[31] == b[31] ? a : 32'hFFC0_0000;
    else if (fp32_is_inf(a)) fp32_add = a;
    else if (fp32_is_inf(b)) fp32_add = b;
    else if (sum == 28'd0) fp32_add = {x[31] & y[31], 31'd0};  // exact cancellation: +0 (-0 + -0: -0)
    else fp32_add = fp32_round(x[31], e, n);
  endfunction

  // a * b.
  function automatic logic [31:0] fp32_mul(input logic [31:0] a, input logic [31:0] b);
    logic s;
    logic [47:0] p;
    logic [26:0] n;
    logic [9:0] ea, eb, sum, need, e, lz;
    s = a[31] ^ b[31];
    ea = {2'b00, a[30:23] == 8'd0 ? 8'd1 : a[30:23]};
    eb = {2'b00, b[30:23] == 8'd0 ? 8'd1 : b[30:23]};
    p = {24'd0, a[30:23] != 8'd0, a[22:0]} * {24'd0, b[30:23] != 8'd0, b[22:0]};
    lz = p == 48'd0 ? 10'd48 : fp32_lzc64({p, 16'd0});
    p = p << lz;  // p[47] the hidden bit, of biased exponent ea + eb - 126 - lz
    n = {p[47:22], |p[21:0]};
    sum = ea + eb;
    need = 10'd127 + lz;
    if (sum >= need) begin
      e = sum - 10'd126 - lz;
    end else begin  // a subnormal (or zero) result: 1 - e places further right, at e = 1
      n = fp32_shr_sticky(n, need - sum);
      e = 10'd1;
    end
    if (fp32_is_nan(a) || fp32_is_nan(b)) fp32_mul = fp32_nan_of(a, b);
    else if (fp32_is_inf(a) || fp32_is_inf(b))
      fp32_mul = a[30:0] == 31'd0 || b[30:0] == 31'd0 ? 32'hFFC0_0000 : {s, 8'hFF, 23'd0};
    else if (a[30:0] == 31'd0 || b[30:0] == 31'd0) fp32_mul = {s, 31'd0};
    else fp32_mul = fp32_round(s, e, n);
  endfunction

  // ---- end of the binary32 add and multiply ----------------------------------------------------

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

  // a <= b as IEEE compares them.
  function automatic logic fp32_le(input logic [31:0] a, input logic [31:0] b);
    fp32_le = fp32_lt(a, b) || fp32_eq(a, b);
  endfunction

  // sqrt(a), correctly rounded, as the host's sqrtf: the significand (a subnormal's normalised)
  // shifted to an even exponent and 50 bits, its integer square root digit by digit (25 bits:
  // the 24 of the result and one more), rounded up when that bit is 1 (a square root is never a
  // tie). +-0 and +inf are themselves, a NaN is quieted, a negative operand gives the default
  // NaN 0xFFC00000; the result of a finite operand is always normal.
  /* verilator lint_off UNUSEDSIGNAL */  // e127[9]: the exponent fits 9 bits
  function automatic logic [31:0] fp32_sqrt(input logic [31:0] a);
    logic [23:0] m;
    logic [9:0] lz, e127;  // e127: the biased exponent plus 127
    logic [49:0] n;
    logic [27:0] rem, trial;
    logic [24:0] root;
    logic ge;
    lz = a[22:0] == 23'd0 ? 10'd0 : fp32_lzc64({a[22:0], 41'd0});  // a subnormal's leading zeros
    if (a[30:23] != 8'd0) begin
      m = {1'b1, a[22:0]};
      e127 = {2'b00, a[30:23]} + 10'd127;
    end else begin
      m = {1'b0, a[22:0]} << (lz + 10'd1);
      e127 = 10'd127 - lz;
    end
    // An odd biased exponent (e127 even) keeps one place more of the significand.
    if (!e127[0]) n = {1'b0, m, 25'd0};
    else n = {m, 26'd0};
    rem = 28'd0;
    root = 25'd0;
    // Each digit without a branch: the trial subtracted under a mask of the compare's bit.
    for (int k = 0; k < 25; k++) begin
      rem = {rem[25:0], n[2*(24-k)+1], n[2*(24-k)]};
      trial = {1'b0, root, 2'b01};
      ge = rem >= trial;
      rem = rem - (trial & {28{ge}});
      root = {root[23:0], ge};
    end
    if (fp32_is_nan(a)) fp32_sqrt = a | 32'h0040_0000;
    else if (a[30:0] == 31'd0) fp32_sqrt = a;
    else if (a[31]) fp32_sqrt = 32'hFFC0_0000;
    else if (fp32_is_inf(a)) fp32_sqrt = a;
    else fp32_sqrt = {1'b0, e127[8:1], root[23:1]} + {31'd0, root[0]};
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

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
