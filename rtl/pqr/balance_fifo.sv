// The Balance FIFO (docs/accel/pqr.md): reorders a neighbour list so that consecutive entries
// start their point records in distinct Point Memory banks. One lane per bank (LANES), each a
// ring of THRESHOLD entries {slot, cost}. The lane of an entry is the bank its record starts
// in: with word interleave, 4-byte bank rows and the records from byte 0, (slot * dims) mod
// LANES (LANES a power of two).
//
// Each cycle: up to IN_PER_CYCLE entries are offered (in_valid a prefix, in list order) and
// accepted in order until one meets a full lane (`stall`: that entry and the ones after it
// wait). Then a round leaves at the end of the cycle if every reachable lane holds an entry
// (or MIN_ROUND_LANES of them, when non-zero), if the input stalled, or if the input has ended
// (in_end: the offered entries are the list's last) and all offered entries were taken. A
// round is the head of every non-empty lane, packed in ascending lane order into out_slot /
// out_cost (entries 0 .. out_count - 1); an entry accepted this cycle into an empty lane can
// leave in the same round. The reachable lanes are those a record can start in: with dims
// = 2^z * odd, the lanes that are multiples of 2^min(z, log2 LANES).
// REVERSE (test only, 0 in the chip) packs the round in descending lane order: the
// co-verification test must catch it.
module balance_fifo #(
    parameter int LANES = 32,
    parameter int THRESHOLD = 8,
    parameter int IN_PER_CYCLE = 8,
    parameter int MIN_ROUND_LANES = 0,
    parameter int REVERSE = 0,
    localparam int LW = LANES > 1 ? $clog2(LANES) : 1,
    localparam int PW = THRESHOLD > 1 ? $clog2(THRESHOLD) : 1,
    localparam int CW = $clog2(THRESHOLD + 1),
    localparam int OW = $clog2(LANES + 1)
) (
    input  logic                       clk,
    input  logic                       rst,
    input  logic [31:0]                dims,
    input  logic [IN_PER_CYCLE-1:0]    in_valid,
    input  logic [IN_PER_CYCLE*32-1:0] in_slot,
    input  logic [IN_PER_CYCLE*32-1:0] in_cost,
    input  logic                       in_end,
    output logic [IN_PER_CYCLE-1:0]    in_ready,
    output logic [IN_PER_CYCLE*LW-1:0] in_lane,
    output logic                       stall,
    output logic                       out_valid,
    output logic                       out_full,
    output logic [OW-1:0]              out_count,
    output logic [LANES*32-1:0]        out_slot,
    output logic [LANES*32-1:0]        out_cost,
    output logic [CW-1:0]              occ_max,
    output logic [LANES-1:0]           reach_mask,
    output logic                       empty
);
  // The rings, lane l's position p at l * THRESHOLD + p: an entry's slot and cost.
  logic [31:0] ring_slot_q [LANES*THRESHOLD], ring_cost_q [LANES*THRESHOLD];
  logic [PW-1:0] head_q [LANES];
  logic [CW-1:0] count_q [LANES];

  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic [PW-1:0] wrap(input int p);
    int w;  // the position; only its low PW bits are the ring's
    w = p >= THRESHOLD ? p - THRESHOLD : p;
    wrap = w[PW-1:0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // The reachable lanes: the trailing zeros of dims, capped at log2 LANES.
  int tz;
  always_comb begin
    tz = LW;
    for (int b = LW - 1; b >= 0; b--)
      if (dims[b]) tz = b;
    if (LANES == 1) tz = 0;
  end
  int reach, want;
  always_comb begin
    reach = LANES >> tz;
    want = MIN_ROUND_LANES == 0 || MIN_ROUND_LANES > reach ? reach : MIN_ROUND_LANES;
    for (int l = 0; l < LANES; l++) reach_mask[l] = (l & ((1 << tz) - 1)) == 0;
  end

  // The offered entries and their lanes.
  logic [LW-1:0] lane [IN_PER_CYCLE];
  /* verilator lint_off UNUSEDSIGNAL */
  always_comb begin
    logic [31:0] prod;  // slot * dims; its low LW bits are the lane
    for (int j = 0; j < IN_PER_CYCLE; j++) begin
      prod = in_slot[j*32+:32] * dims;
      lane[j] = LANES == 1 ? '0 : prod[LW-1:0];
      in_lane[j*LW+:LW] = lane[j];
    end
  end
  /* verilator lint_on UNUSEDSIGNAL */

  // Acceptance, in order: cnt_a is each lane's count after this cycle's entries, wpos each
  // accepted entry's ring position; byp is the first entry taken into an empty lane (its head).
  logic [CW-1:0] cnt_a [LANES];
  logic [PW-1:0] wpos [IN_PER_CYCLE];
  logic [LANES-1:0] byp_v;
  logic [31:0] byp_slot [LANES], byp_cost [LANES];
  logic blocked;
  always_comb begin
    for (int l = 0; l < LANES; l++) begin
      cnt_a[l] = count_q[l];
      byp_v[l] = 1'b0;
      byp_slot[l] = '0;
      byp_cost[l] = '0;
    end
    blocked = 1'b0;
    stall = 1'b0;
    in_ready = '0;
    for (int j = 0; j < IN_PER_CYCLE; j++) begin
      wpos[j] = '0;
      if (!in_valid[j]) blocked = 1'b1;
      if (!blocked) begin
        if ({{(32 - CW) {1'b0}}, cnt_a[lane[j]]} >= THRESHOLD) begin
          stall = 1'b1;
          blocked = 1'b1;
        end else begin
          in_ready[j] = 1'b1;
          wpos[j] = wrap({{(32 - PW) {1'b0}}, head_q[lane[j]]} + {{(32 - CW) {1'b0}}, cnt_a[lane[j]]});
          if (count_q[lane[j]] == 0 && !byp_v[lane[j]]) begin
            byp_v[lane[j]] = 1'b1;
            byp_slot[lane[j]] = in_slot[j*32+:32];
            byp_cost[lane[j]] = in_cost[j*32+:32];
          end
          cnt_a[lane[j]] = cnt_a[lane[j]] + 1'b1;
        end
      end
    end
  end

  // The round's condition.
  int nonempty;
  always_comb begin
    nonempty = 0;
    occ_max = '0;
    for (int l = 0; l < LANES; l++) begin
      if (cnt_a[l] != 0) nonempty++;
      if (cnt_a[l] > occ_max) occ_max = cnt_a[l];
    end
    out_full = nonempty >= want;
    out_valid = nonempty != 0 && (out_full || stall || in_end);
  end

  // The round: the heads of the non-empty lanes, packed in lane order (all zero in a cycle
  // without a round).
  always_comb begin
    logic [OW-1:0] idx;
    int l;
    logic [31:0] h_slot, h_cost;
    idx = '0;
    l = 0;
    h_slot = '0;
    h_cost = '0;
    out_slot = '0;
    out_cost = '0;
    if (out_valid) begin
      for (int n = 0; n < LANES; n++) begin
        l = REVERSE != 0 ? LANES - 1 - n : n;
        h_slot = count_q[l] != 0 ? ring_slot_q[l*THRESHOLD+{{(32 - PW) {1'b0}}, head_q[l]}] : byp_slot[l];
        h_cost = count_q[l] != 0 ? ring_cost_q[l*THRESHOLD+{{(32 - PW) {1'b0}}, head_q[l]}] : byp_cost[l];
        if (cnt_a[l] != 0) begin
          out_slot[idx*32+:32] = h_slot;
          out_cost[idx*32+:32] = h_cost;
          idx = idx + 1'b1;
        end
      end
    end
    out_count = idx;
  end

  always_comb begin
    empty = 1'b1;
    for (int l = 0; l < LANES; l++)
      if (count_q[l] != 0) empty = 1'b0;
  end

  always_ff @(posedge clk) begin
    if (rst) begin
      for (int l = 0; l < LANES; l++) begin
        head_q[l] <= '0;
        count_q[l] <= '0;
      end
    end else begin
      for (int l = 0; l < LANES; l++) begin
        if (out_valid && cnt_a[l] != 0) begin
          count_q[l] <= cnt_a[l] - 1'b1;
          head_q[l] <= wrap({{(32 - PW) {1'b0}}, head_q[l]} + 1);
        end else begin
          count_q[l] <= cnt_a[l];
        end
      end
      for (int j = 0; j < IN_PER_CYCLE; j++)
        if (in_ready[j]) begin
          ring_slot_q[{{(32 - LW) {1'b0}}, lane[j]}*THRESHOLD+{{(32 - PW) {1'b0}}, wpos[j]}] <= in_slot[j*32+:32];
          ring_cost_q[{{(32 - LW) {1'b0}}, lane[j]}*THRESHOLD+{{(32 - PW) {1'b0}}, wpos[j]}] <= in_cost[j*32+:32];
        end
    end
  end

endmodule
