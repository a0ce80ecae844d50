// The Query Filter of the Hierarchical Query Distributor (docs/accel/kdtree.md, rtl/README.md):
// the Query History's ids. ENTRIES entries in all, the TTU sets' shares side by side: set s
// holds entries s * per_set .. s * per_set + per_set - 1 (per_set = ENTRIES / sets, run-time,
// 0: no set holds any). Each share is a ring with FIFO replacement: a set's `next` pointer
// names its oldest entry.
//
// A lookup (lk_valid, in cycle 0) compares lk_key with every valid entry of set lk_set; the
// lowest matching entry wins. The answer is out in cycle CYCLES (>= 1): lk_done, lk_hit and
// lk_entry, the entry's index within its set. A record (wr_valid) writes wr_key at the set's
// oldest entry at the end of its cycle and advances the pointer; wr_entry (that index) and
// wr_evict (it held an id) are out in the same cycle. clr forgets every id and resets the
// pointers (it wins over a record in its cycle). The caller keeps lk_set and wr_set below the
// sets whose share per_set gives, and records only into a set that holds entries.
// EVICT_FLIP (test only, 0 in the chip): a full set's record replaces its newest entry instead
// of its oldest; the co-verification test must catch it.
module query_filter #(
    parameter int ENTRIES = 64,
    parameter int CYCLES = 1,
    parameter int EVICT_FLIP = 0,
    localparam int EW = $clog2(ENTRIES + 1),
    localparam int SW = $clog2(ENTRIES),
    localparam int BW = 16 + EW
) (
    input  logic          clk,
    input  logic          rst,
    input  logic [EW-1:0] per_set,
    input  logic          clr,
    input  logic          lk_valid,
    input  logic [15:0]   lk_set,
    input  logic [31:0]   lk_key,
    output logic          lk_done,
    output logic          lk_hit,
    output logic [EW-1:0] lk_entry,
    input  logic          wr_valid,
    input  logic [15:0]   wr_set,
    input  logic [31:0]   wr_key,
    output logic [EW-1:0] wr_entry,
    output logic          wr_evict
);
  logic [31:0] key_q[ENTRIES];
  logic [ENTRIES-1:0] valid_q;
  logic [EW-1:0] next_q[ENTRIES];  // per set

  // The compare: set lk_set's share, the lowest valid entry holding lk_key.
  logic [BW-1:0] lk_base;
  logic hit;
  logic [EW-1:0] entry;
  always_comb begin
    logic [BW-1:0] iw;
    lk_base = {{EW{1'b0}}, lk_set} * {16'd0, per_set};
    hit = 1'b0;
    entry = '0;
    for (int i = ENTRIES - 1; i >= 0; i--) begin
      iw = i[BW-1:0];
      if (valid_q[i] && key_q[i] == lk_key && iw >= lk_base && iw < lk_base + {16'd0, per_set}) begin
        hit = 1'b1;
        entry = iw[EW-1:0] - lk_base[EW-1:0];
      end
    end
  end

  // The record: the set's oldest entry (EVICT_FLIP: a full set's newest).
  logic [SW-1:0] wset;
  logic [EW-1:0] wnext, wslot, wadv;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [BW-1:0] widx;  // below ENTRIES: the caller keeps wr_set in range
  /* verilator lint_on UNUSEDSIGNAL */
  logic full;
  always_comb begin
    wset = wr_set[SW-1:0];
    wnext = next_q[wset];
    widx = {{EW{1'b0}}, wr_set} * {16'd0, per_set} + {16'd0, wnext};
    full = valid_q[widx[SW-1:0]];
    wadv = wnext + 1'b1 == per_set ? '0 : wnext + 1'b1;
    wslot = wnext;
    if (EVICT_FLIP != 0 && full) begin
      wslot = wnext == '0 ? per_set - 1'b1 : wnext - 1'b1;
      wadv = wnext;
      widx = {{EW{1'b0}}, wr_set} * {16'd0, per_set} + {16'd0, wslot};
    end
    wr_entry = wslot;
    wr_evict = full;
  end

  always_ff @(posedge clk) begin
    if (rst || clr) begin
      valid_q <= '0;
      for (int s = 0; s < ENTRIES; s++) next_q[s] <= '0;
    end else if (wr_valid) begin
      valid_q[widx[SW-1:0]] <= 1'b1;
      key_q[widx[SW-1:0]] <= wr_key;
      next_q[wset] <= wadv;
    end
  end

  // The answer's stages: CYCLES registers.
  logic v_q[CYCLES];
  logic h_q[CYCLES];
  logic [EW-1:0] e_q[CYCLES];
  always_ff @(posedge clk) begin
    if (rst) begin
      for (int s = 0; s < CYCLES; s++) v_q[s] <= 1'b0;
    end else begin
      v_q[0] <= lk_valid;
      for (int s = 1; s < CYCLES; s++) v_q[s] <= v_q[s-1];
    end
    h_q[0] <= hit;
    e_q[0] <= entry;
    for (int s = 1; s < CYCLES; s++) begin
      h_q[s] <= h_q[s-1];
      e_q[s] <= e_q[s-1];
    end
  end
  always_comb begin
    lk_done = v_q[CYCLES-1];
    lk_hit = v_q[CYCLES-1] && h_q[CYCLES-1];
    lk_entry = e_q[CYCLES-1];
  end

endmodule
