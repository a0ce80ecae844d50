// binary64 helpers of the accelerator's datapaths (the 2D Collision Detection Unit's traversal),
// bit-exact with the host's double in the default FP environment: IEEE 754 binary64 with round
// to nearest even, subnormal operands and results, infinities and overflow to infinity. A NaN
// operand gives a quiet NaN (the first NaN operand quieted), inf - inf, 0 / 0 and inf / inf
// x86's default NaN 0xFFF8000000000000. Plain functions: combinational, synthesizable; a
// datapath registers around them as its cycle model says.
package arborist_fp64_pkg;

  /* verilator lint_off UNUSEDSIGNAL */  // the sign bit
  function automatic logic fp64_is_nan(input logic [63:0] a);
    fp64_is_nan = a[62:52] == 11'h7FF && a[51:0] != 52'd0;
  endfunction

  function automatic logic fp64_is_inf(input logic [63:0] a);
    fp64_is_inf = a[62:52] == 11'h7FF && a[51:0] == 52'd0;
  endfunction

  function automatic logic fp64_is_zero(input logic [63:0] a);
    fp64_is_zero = a[62:0] == 63'd0;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // The result of an operation with a NaN operand.
  function automatic logic [63:0] fp64_nan_of(input logic [63:0] a, input logic [63:0] b);
    if (fp64_is_nan(a)) fp64_nan_of = a | 64'h0008_0000_0000_0000;
    else if (fp64_is_nan(b)) fp64_nan_of = b | 64'h0008_0000_0000_0000;
    else fp64_nan_of = 64'hFFF8_0000_0000_0000;
  endfunction

  // Shifts m right by d places (capped at 56), the bits shifted out ORed into bit 0 (sticky).
  function automatic logic [55:0] fp64_shr_sticky(input logic [55:0] m, input logic [12:0] d);
    logic [111:0] s;
    s = {m, 56'd0} >> (d > 13'd56 ? 13'd56 : d);
    fp64_shr_sticky = {s[111:57], s[56] | (|s[55:0])};
  endfunction

  // Rounds m to nearest even and packs it: m[55:3] the significand (m[55] the hidden bit, 0 only
  // for a subnormal, at e == 1), m[2] the guard bit, m[1:0] round and sticky; e the biased
  // exponent (>= 1). A rounding carry raises the exponent; e >= 2047 is an infinity.
  function automatic logic [63:0] fp64_round(input logic s, input logic [12:0] e, input logic [55:0] m);
    logic [53:0] r;
    logic [12:0] eo;
    r = {1'b0, m[55:3]} + {53'd0, m[2] & (m[3] | m[1] | m[0])};
    eo = e + {12'd0, r[53]};
    if (r[53]) r = r >> 1;
    if (eo >= 13'd2047) fp64_round = {s, 11'h7FF, 52'd0};
    else fp64_round = {s, r[52] ? eo[10:0] : 11'd0, r[51:0]};
  endfunction

  // The number of leading zeros of m (56 when m is 0): a binary search, halving the window each
  // step (the usual leading-zero counter, and few operations for a simulator).
  function automatic logic [12:0] fp64_lz56(input logic [55:0] m);
    logic [63:0] t;
    logic [12:0] z;
    t = {m, 8'd0};
    z = 13'd0;
    if (t[63:32] == 32'd0) begin z = z + 13'd32; t = t << 32; end
    if (t[63:48] == 16'd0) begin z = z + 13'd16; t = t << 16; end
    if (t[63:56] == 8'd0) begin z = z + 13'd8; t = t << 8; end
    if (t[63:60] == 4'd0) begin z = z + 13'd4; t = t << 4; end
    if (t[63:62] == 2'd0) begin z = z + 13'd2; t = t << 2; end
    if (!t[63]) z = z + 13'd1;
    fp64_lz56 = m == 56'd0 ? 13'd56 : z;
  endfunction

  // a + b.
  function automatic logic [63:0] fp64_add(input logic [63:0] a, input logic [63:0] b);
    logic [63:0] x, y;       // |x| >= |y|
    logic [55:0] mx, my, n;  // significands with the hidden bit and three guard bits
    logic [56:0] sum;
    logic [12:0] ex, ey, e, lz, sh;
    // |a| >= |b| as magnitudes (NaN-free: the NaN cases are decided last).
    if (a[62:0] >= b[62:0]) begin
      x = a;
      y = b;
    end else begin
      x = b;
      y = a;
    end
    ex = {2'b00, x[62:52] == 11'd0 ? 11'd1 : x[62:52]};
    ey = {2'b00, y[62:52] == 11'd0 ? 11'd1 : y[62:52]};
    mx = {x[62:52] != 11'd0, x[51:0], 3'b000};
    my = fp64_shr_sticky({y[62:52] != 11'd0, y[51:0], 3'b000}, ex - ey);
    if (x[63] == y[63]) sum = {1'b0, mx} + {1'b0, my};
    else sum = {1'b0, mx} - {1'b0, my};
    if (sum[56]) begin
      n = {sum[56:2], sum[1] | sum[0]};
      e = ex + 13'd1;
    end else begin
      // Normalise left, down to the smallest exponent (a subnormal stays one).
      n = sum[55:0];
      lz = fp64_lz56(n);
      sh = lz < ex - 13'd1 ? lz : ex - 13'd1;
      n = n << sh;
      e = ex - sh;
    end
    if (fp64_is_nan(a) || fp64_is_nan(b)) fp64_add = fp64_nan_of(a, b);
    else if (fp64_is_inf(a) && fp64_is_inf(b)) fp64_add = a[63] == b[63] ? a : 64'hFFF8_0000_0000_0000;
    else if (fp64_is_inf(a)) fp64_add = a;
    else if (fp64_is_inf(b)) fp64_add = b;
    else if (sum == 57'd0) fp64_add = {x[63] & y[63], 63'd0};  // exact cancellation: +0 (-0 + -0: -0)
    else fp64_add = fp64_round(x[63], e, n);
  endfunction

  // a - b.
  function automatic logic [63:0] fp64_sub(input logic [63:0] a, input logic [63:0] b);
    fp64_sub = fp64_add(a, {~b[63], b[62:0]});
  endfunction

  // -a (the sign flipped, as the host's unary minus).
  function automatic logic [63:0] fp64_neg(input logic [63:0] a);
    fp64_neg = {~a[63], a[62:0]};
  endfunction

  /* verilator lint_off UNUSEDSIGNAL */  // the sign bit; the shift's high bits
  // A finite non-zero operand's significand with its leading one at bit 52 and its exponent
  // (unbiased-plus-1023, as a signed int: below 1 for a subnormal).
  function automatic logic [52:0] fp64_norm_mant(input logic [63:0] a);
    logic [55:0] m;
    m = {3'b000, a[62:52] != 11'd0, a[51:0]};
    fp64_norm_mant = m[52:0] << (fp64_lz56(m) - 13'd3);
  endfunction

  function automatic int fp64_norm_exp(input logic [63:0] a);
    logic [55:0] m;
    m = {3'b000, a[62:52] != 11'd0, a[51:0]};
    fp64_norm_exp = (a[62:52] == 11'd0 ? 1 : {21'd0, a[62:52]}) - ({19'd0, fp64_lz56(m)} - 3);
  endfunction

  // a / b, correctly rounded: a restoring division of the normalised significands, 57 quotient
  // bits and the remainder as the sticky bit.
  function automatic logic [63:0] fp64_div(input logic [63:0] a, input logic [63:0] b);
    logic s;
    logic [52:0] ma, mb;
    logic [54:0] rem;
    logic [56:0] q;
    logic [55:0] n;
    int e, d;
    s = a[63] ^ b[63];
    ma = fp64_norm_mant(a);
    mb = fp64_norm_mant(b);
    rem = {2'b00, ma};
    // Each quotient bit without a branch: the divisor subtracted under a mask of the compare's bit.
    for (int i = 56; i >= 0; i--) begin
      q[i] = rem >= {2'b00, mb};
      rem = (rem - ({2'b00, mb} & {55{q[i]}})) << 1;
    end
    // q = floor(ma / mb * 2^56), in [2^55, 2^57).
    e = fp64_norm_exp(a) - fp64_norm_exp(b) + 1023;
    if (q[56]) begin
      n = {q[56:2], q[1] | q[0] | (rem != 55'd0)};
    end else begin
      n = {q[55:1], q[0] | (rem != 55'd0)};
      e = e - 1;
    end
    if (e < 1) begin  // a subnormal (or zero) result: 1 - e places further right, at e = 1
      d = 1 - e > 56 ? 56 : 1 - e;
      n = fp64_shr_sticky(n, d[12:0]);
      e = 1;
    end
    if (fp64_is_nan(a) || fp64_is_nan(b)) fp64_div = fp64_nan_of(a, b);
    else if ((fp64_is_inf(a) && fp64_is_inf(b)) || (fp64_is_zero(a) && fp64_is_zero(b)))
      fp64_div = 64'hFFF8_0000_0000_0000;
    else if (fp64_is_inf(a) || fp64_is_zero(b)) fp64_div = {s, {11'h7FF, 52'd0}};
    else if (fp64_is_inf(b) || fp64_is_zero(a)) fp64_div = {s, 63'd0};
    else if (e >= 2047) fp64_div = {s, {11'h7FF, 52'd0}};
    else fp64_div = fp64_round(s, e[12:0], n);
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // a == b as IEEE compares them: +0 equals -0, a NaN equals nothing.
  function automatic logic fp64_eq(input logic [63:0] a, input logic [63:0] b);
    fp64_eq = !fp64_is_nan(a) && !fp64_is_nan(b) && (a == b || (fp64_is_zero(a) && fp64_is_zero(b)));
  endfunction

  // a < b as IEEE compares them (sign-magnitude order; +0 and -0 equal; false with a NaN).
  function automatic logic fp64_lt(input logic [63:0] a, input logic [63:0] b);
    if (fp64_is_nan(a) || fp64_is_nan(b) || fp64_eq(a, b)) fp64_lt = 1'b0;
    else if (a[63] != b[63]) fp64_lt = a[63];      // the negative one is lower
    else if (!a[63]) fp64_lt = a[62:0] < b[62:0];  // both positive: magnitude order
    else fp64_lt = a[62:0] > b[62:0];              // both negative: reversed
  endfunction

  // a <= b (false with a NaN).
  function automatic logic fp64_le(input logic [63:0] a, input logic [63:0] b);
    fp64_le = fp64_lt(a, b) || fp64_eq(a, b);
  endfunction

  // The binary32 a as a binary64, exactly (a NaN quieted, its payload kept, as x86 converts).
  function automatic logic [63:0] fp64_of_fp32(input logic [31:0] a);
    logic [12:0] lz;
    logic [55:0] m;
    logic [10:0] e;
    if (a[30:23] == 8'hFF) begin
      fp64_of_fp32 = {a[31], 11'h7FF, a[22:0] == 23'd0 ? 1'b0 : 1'b1, a[21:0], 29'd0};
    end else if (a[30:23] == 8'd0) begin
      if (a[22:0] == 23'd0) begin
        fp64_of_fp32 = {a[31], 63'd0};
      end else begin
        // subnormal: a[22:0] * 2^-149, its leading one at bit 55 - lz: exponent 874 + 55 - lz
        m = {33'd0, a[22:0]};
        lz = fp64_lz56(m);
        m = m << (lz - 13'd3);  // the leading one at bit 52
        e = 11'd929 - lz[10:0];
        fp64_of_fp32 = {a[31], e, m[51:0]};
      end
    end else begin
      fp64_of_fp32 = {a[31], {3'b000, a[30:23]} + 11'd896, a[22:0], 29'd0};
    end
  endfunction

  // The signed 64-bit integer v as a binary64, rounded to nearest even.
  function automatic logic [63:0] fp64_of_i64(input logic [63:0] v);
    logic [63:0] u, m;
    logic [12:0] p;
    u = v[63] ? -v : v;  // |v| (2^63 for the most negative)
    p = 13'd0;
    for (int i = 0; i < 64; i++)
      if (u[i]) p = i[12:0];
    m = u << (13'd63 - p);  // the leading one at bit 63
    if (u == 64'd0) fp64_of_i64 = 64'd0;
    else fp64_of_i64 = fp64_round(v[63], 13'd1023 + p, {m[63:9], |m[8:0]});
  endfunction

  // floor(a) as a signed 64-bit integer (std::floor, then the conversion to long). Beyond the
  // range of long, and for a NaN, x86's integer indefinite 0x8000000000000000 (the conversion
  // the host's C++ leaves undefined there).
  function automatic logic [63:0] fp64_floor_i64(input logic [63:0] a);
    logic [52:0] m;
    logic [116:0] w;
    logic [63:0] ip;
    logic frac;
    int e;
    m = {a[62:52] != 11'd0, a[51:0]};
    e = {21'd0, a[62:52]} - 1023;  // a = m * 2^(e - 52)
    if (e < 0) begin
      ip = 64'd0;
      frac = a[62:0] != 63'd0;
    end else if (e <= 52) begin
      w = {64'd0, m} << (12 + e);  // the integer part in w[116:64], the fraction below
      ip = {11'd0, w[116:64]};
      frac = w[63:0] != 64'd0;
    end else begin
      ip = {11'd0, m} << ((e - 52) & 63);
      frac = 1'b0;
    end
    if (fp64_is_nan(a) || e >= 63) fp64_floor_i64 = 64'h8000_0000_0000_0000;
    else if (a[63]) fp64_floor_i64 = -ip - {63'd0, frac};
    else fp64_floor_i64 = ip;
  endfunction

endpackage
