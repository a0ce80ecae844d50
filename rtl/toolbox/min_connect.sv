// A Min-Connect Unit (docs/accel/toolbox.md, rtl/README.md): for a node x about to join the
// tree, the open neighbour y with the lowest g(y) + c(y, x) (binary32), ties to the lower id.
// `start` (cycle 0) gives x's list length, who may be the parent and the state table's base.
// One list entry is issued every II cycles (cycles 0, II, 2 II, ...): its state word is read at
// rd_addr = state_base + slot * 16, from the entry the unit names at ent_index. The issue ends
// at the slot after the last entry (cycle count * II), or at a read refused with rd_err (a bus
// error: ok falls). State words come back in any order, up to LANES a cycle, each with its
// request's tag (the entry's index, slot and edge cost); each is added to its edge cost and
// compared at the end of the cycle it arrives in (into the compare stage's registers). An
// entry is a candidate when its set is Open and, with own_tree_only, its tree is `tree`; the
// choice is the candidate of the lowest sum, then the lowest id, then the first in the list (a
// sum of +inf or NaN is never chosen): the sequential scan's result in any arrival order.
// `done` rises COMPARE_CYCLES (at least 1) cycles after the cycle in which the issue has ended
// and the last word is in; the outputs hold until the next start.
// TIE_FLIP (test only, 0 in the chip) gives equal sums to the higher id: the co-verification
// test must catch it.
module min_connect #(
    parameter int II = 1,
    parameter int COMPARE_CYCLES = 1,
    parameter int LANES = 32,
    parameter int TIE_FLIP = 0
) (
    input  logic                  clk,
    input  logic                  rst,
    // a search
    input  logic                  start,
    input  logic [31:0]           count,
    input  logic                  own_tree_only,
    input  logic [31:0]           tree,
    input  logic [63:0]           state_base,
    // the list entry to issue next
    output logic [31:0]           ent_index,
    input  logic [31:0]           ent_slot,
    // the state read
    output logic                  rd_valid,
    output logic [63:0]           rd_addr,
    input  logic                  rd_err,
    // state words back (lane i in bits 32 i + 31 .. 32 i), each with its tag
    input  logic [LANES-1:0]      st_valid,
    input  logic [LANES*32-1:0]   st_index,
    input  logic [LANES*32-1:0]   st_slot,
    input  logic [LANES*32-1:0]   st_cost,
    input  logic [LANES*32-1:0]   st_g,
    input  logic [LANES*32-1:0]   st_id,
    input  logic [LANES*32-1:0]   st_flags,
    // the choice
    output logic                  busy,
    output logic                  done,
    output logic                  found,
    output logic                  ok,
    output logic [31:0]           parent,
    output logic [31:0]           cost,
    output logic [31:0]           parent_id,
    output logic [31:0]           n_entries,
    output logic [31:0]           n_open
);
  localparam int IIW = $clog2(II + 1) + 1;
  localparam int CW = $clog2(COMPARE_CYCLES + 1) + 1;
  localparam int IIM1 = II - 1;
  localparam int CC = COMPARE_CYCLES;
  localparam logic [1:0] kOpen = 2'd2;
  localparam logic [31:0] kNoSlot = 32'hFFFF_FFFF, kInf = 32'h7F80_0000;

  // (a_cost, a_id, a_index) is chosen over (b_cost, b_id, b_index): the lower sum, then the
  // lower id, then the earlier entry.
  function automatic logic better(input logic [31:0] a_cost, input logic [31:0] a_id, input logic [31:0] a_index,
                                  input logic [31:0] b_cost, input logic [31:0] b_id, input logic [31:0] b_index);
    if (!arborist_fp32_pkg::fp32_eq(a_cost, b_cost)) better = arborist_fp32_pkg::fp32_lt(a_cost, b_cost);
    else if (a_id != b_id) better = TIE_FLIP != 0 ? a_id > b_id : a_id < b_id;
    else better = a_index < b_index;
  endfunction

  logic busy_q, issue_end_q, err_q, best_valid_q;
  logic [31:0] count_q, k_q, tree_q, outstanding_q, n_entries_q, n_open_q;
  logic own_q;
  logic [63:0] base_q;
  logic [IIW-1:0] ii_q;  // cycles to the next issue slot
  logic [CW-1:0] cd_q;   // the compare stage's countdown to done
  logic [31:0] best_cost_q, best_id_q, best_index_q, best_slot_q;

  // This cycle's search: the start's inputs in cycle 0, the registers after.
  logic active;
  logic [31:0] cnt_c, k_c, tree_c;
  logic own_c;
  logic [63:0] base_c;
  assign active = start || busy_q;
  assign cnt_c = start ? count : count_q;
  assign k_c = start ? 32'd0 : k_q;
  assign tree_c = start ? tree : tree_q;
  assign own_c = start ? own_tree_only : own_q;
  assign base_c = start ? state_base : base_q;

  // The issue: one entry per slot; the slot after the last entry (or a refused read) ends it.
  logic slot_now, end_now, issue_over;
  assign slot_now = start || (busy_q && !issue_end_q && ii_q == 0);
  assign rd_valid = slot_now && k_c < cnt_c;
  assign ent_index = k_c;
  assign rd_addr = base_c + {28'd0, ent_slot, 4'b0000};
  assign end_now = slot_now && (k_c >= cnt_c || rd_err);
  assign issue_over = (!start && issue_end_q) || end_now;

  // The words in this cycle.
  logic [31:0] arrived;
  always_comb begin
    arrived = 32'd0;
    for (int i = 0; i < LANES; i++)
      if (st_valid[i]) arrived = arrived + 32'd1;
  end

  // Reads in flight after this cycle; the search is complete when none is and the issue is over.
  logic [31:0] outstanding_c;
  assign outstanding_c = (start ? 32'd0 : outstanding_q) + {31'd0, rd_valid && !rd_err} - arrived;
  logic complete_c;
  assign complete_c = active && issue_over && outstanding_c == 0;

  always_ff @(posedge clk) begin
    if (rst) begin
      busy_q <= 1'b0;
      issue_end_q <= 1'b0;
      err_q <= 1'b0;
      cd_q <= '0;
      n_entries_q <= '0;
      outstanding_q <= '0;
    end else begin
      if (cd_q != 0) cd_q <= cd_q - 1'b1;
      if (active) begin
        count_q <= cnt_c;
        tree_q <= tree_c;
        own_q <= own_c;
        base_q <= base_c;
        outstanding_q <= outstanding_c;
        n_entries_q <= (start ? 32'd0 : n_entries_q) + {31'd0, rd_valid};
        err_q <= (!start && err_q) || (rd_valid && rd_err);
        issue_end_q <= issue_over;
        if (slot_now && !end_now) begin
          k_q <= k_c + 1;
          ii_q <= IIM1[IIW-1:0];
        end else if (ii_q != 0) begin
          ii_q <= ii_q - 1'b1;
        end
        busy_q <= !complete_c;
        if (complete_c) cd_q <= CC[CW-1:0];
      end
    end
  end

  // The compare stage: the words of this cycle, each a candidate when its set is Open (and, with
  // own_tree_only, its tree is the search's), its sum g + c against the best so far, at the
  // clock edge (the stage's registers; a simulator evaluates it once a cycle).
  always_ff @(posedge clk) begin : p_compare
    logic bv;
    logic [31:0] bc, bi, bx, bs, sum, n;
    if (rst) begin
      best_valid_q <= 1'b0;
      n_open_q <= '0;
    end else if (active) begin
      bv = best_valid_q && !start;
      bc = best_cost_q;
      bi = best_id_q;
      bx = best_index_q;
      bs = best_slot_q;
      n = start ? 32'd0 : n_open_q;
      for (int i = 0; i < LANES; i++) begin
        if (st_valid[i] && st_flags[32*i+:2] == kOpen && (!own_c || {8'd0, st_flags[32*i+8+:24]} == tree_c)) begin
          n = n + 32'd1;
          sum = arborist_fp32_pkg::fp32_add(st_g[32*i+:32], st_cost[32*i+:32]);
          if (!arborist_fp32_pkg::fp32_is_nan(sum) && sum != kInf &&
              (!bv || better(sum, st_id[32*i+:32], st_index[32*i+:32], bc, bi, bx))) begin
            bv = 1'b1;
            bc = sum;
            bi = st_id[32*i+:32];
            bx = st_index[32*i+:32];
            bs = st_slot[32*i+:32];
          end
        end
      end
      best_valid_q <= bv;
      best_cost_q <= bc;
      best_id_q <= bi;
      best_index_q <= bx;
      best_slot_q <= bs;
      n_open_q <= n;
    end
  end

  // The choice is out COMPARE_CYCLES (at least 1) cycles after the cycle the search completes in.
  assign busy = busy_q || cd_q != 0;
  assign done = cd_q == 1;
  assign found = best_valid_q;
  assign ok = !err_q;
  assign parent = best_valid_q ? best_slot_q : kNoSlot;
  assign cost = best_valid_q ? best_cost_q : kInf;
  assign parent_id = best_valid_q ? best_id_q : 32'd0;
  assign n_entries = n_entries_q;
  assign n_open = n_open_q;

endmodule
