// The Commit Arbiter (docs/accel/toolbox.md): the atomic min over one round's relaxation claims.
// Claims stream in one a cycle (in_first marks a round's first, in_last its last) into a
// comparator table kept in ascending x_id: a claim for a node already in the table replaces its
// entry when it beats it (lower cost, then tree, parent_id, parent slot, x slot); a claim for a
// new node is inserted in order, the entries above it shifting up a place. A claim is staged a
// cycle (its inputs registered) and meets the table in the next, the first of the COMPARE_CYCLES
// (at least 1): COMPARE_CYCLES after the last claim `done` rises for one cycle; the winners are
// then read out in ascending x_id at rd_index (entries 0 .. count - 1). More distinct nodes in a
// round than DEPTH raise `overflow` (sticky until the next round) and drop the claim.
// TIE_FLIP (test only, 0 in the chip) reverses the tree tie-break: the co-verification test
// must catch it.
module commit_arbiter #(
    parameter int DEPTH = 512,
    parameter int COMPARE_CYCLES = 1,
    parameter int TIE_FLIP = 0
) (
    input  logic                     clk,
    input  logic                     rst,
    input  logic                     in_valid,
    input  logic                     in_first,
    input  logic                     in_last,
    input  logic [31:0]              in_x,
    input  logic [31:0]              in_x_id,
    input  logic [31:0]              in_cost,
    input  logic [31:0]              in_tree,
    input  logic [31:0]              in_parent,
    input  logic [31:0]              in_parent_id,
    output logic                     done,
    output logic                     overflow,
    output logic [$clog2(DEPTH+1)-1:0] count,
    input  logic [$clog2(DEPTH)-1:0] rd_index,
    output logic [31:0]              rd_x,
    output logic [31:0]              rd_x_id,
    output logic [31:0]              rd_cost,
    output logic [31:0]              rd_tree,
    output logic [31:0]              rd_parent,
    output logic [31:0]              rd_parent_id
);
  localparam int CW = $clog2(COMPARE_CYCLES + 1) + 1;

  // The table, a field per array (the entry of a claim: x, x_id, cost, tree, parent, parent_id).
  logic [31:0] x_q [DEPTH], x_id_q [DEPTH], cost_q [DEPTH], tree_q [DEPTH], parent_q [DEPTH], parent_id_q [DEPTH];
  logic [DEPTH-1:0] valid_q;
  logic [$clog2(DEPTH+1)-1:0] count_q;
  logic [CW-1:0] wait_q;
  logic done_q, overflow_q;

  // The claim stage: the claim taken in the previous cycle, compared against the table in this
  // one (the first of the COMPARE_CYCLES: the table holds it at this cycle's end).
  logic c_valid_q, c_first_q, c_last_q;
  logic [31:0] c_x_q, c_x_id_q, c_cost_q, c_tree_q, c_parent_q, c_parent_id_q;

  // The table as the staged claim sees it: empty for a round's first claim.
  logic [DEPTH-1:0] live;
  assign live = c_first_q ? '0 : valid_q;

  // Per entry: it holds the claim's node; its node is below the claim's (the insertion point is
  // the number of those, the entries being in ascending x_id). The matching entry (at most one:
  // a node has one entry) is muxed out to a single comparator.
  logic [DEPTH-1:0] match, below;
  logic [31:0] m_x, m_cost, m_tree, m_parent, m_parent_id;
  always_comb begin
    m_x = '0;
    m_cost = '0;
    m_tree = '0;
    m_parent = '0;
    m_parent_id = '0;
    for (int i = 0; i < DEPTH; i++) begin
      match[i] = live[i] && x_id_q[i] == c_x_id_q;
      below[i] = live[i] && x_id_q[i] < c_x_id_q;
      if (match[i]) begin
        m_x = x_q[i];
        m_cost = cost_q[i];
        m_tree = tree_q[i];
        m_parent = parent_q[i];
        m_parent_id = parent_id_q[i];
      end
    end
  end

  // The staged claim beats the matching entry (x_id, equal in both, is not compared).
  logic beats;
  always_comb begin
    if (!arborist_fp32_pkg::fp32_eq(c_cost_q, m_cost)) beats = arborist_fp32_pkg::fp32_lt(c_cost_q, m_cost);
    else if (c_tree_q != m_tree) beats = TIE_FLIP != 0 ? c_tree_q > m_tree : c_tree_q < m_tree;
    else if (c_parent_id_q != m_parent_id) beats = c_parent_id_q < m_parent_id;
    else if (c_parent_q != m_parent) beats = c_parent_q < m_parent;
    else beats = c_x_q < m_x;
  end
  logic any_match;
  assign any_match = |match;
  logic full;
  assign full = live[DEPTH-1];

  always_ff @(posedge clk) begin
    done_q <= 1'b0;
    if (rst) begin
      c_valid_q <= 1'b0;
      valid_q <= '0;
      count_q <= '0;
      wait_q <= '0;
      overflow_q <= 1'b0;
    end else begin
      c_valid_q <= in_valid;
      if (in_valid) begin
        c_first_q <= in_first;
        c_last_q <= in_last;
        c_x_q <= in_x;
        c_x_id_q <= in_x_id;
        c_cost_q <= in_cost;
        c_tree_q <= in_tree;
        c_parent_q <= in_parent;
        c_parent_id_q <= in_parent_id;
      end
      if (wait_q != 0) begin
        wait_q <= wait_q - 1'b1;
        if (wait_q == 1) done_q <= 1'b1;
      end
      if (c_valid_q) begin
        if (c_first_q) overflow_q <= 1'b0;
        if (!any_match) begin
          if (full) overflow_q <= 1'b1;
          else valid_q <= {live[DEPTH-2:0], 1'b1};
        end
        if (c_first_q) count_q <= 1;
        else if (!any_match && !full) count_q <= count_q + 1'b1;
        if (c_last_q) begin
          if (COMPARE_CYCLES == 1) done_q <= 1'b1;
          else wait_q <= COMPARE_CYCLES[CW-1:0] - 1'b1;
        end
      end
    end
  end

  // The entries: the staged claim replaces the entry of its node when it beats it; a new node is
  // inserted at the first entry not below it, the ones above shifting up a place.
  logic [DEPTH-1:0] load_in, load_below;
  always_comb begin
    load_in = '0;
    load_below = '0;
    if (c_valid_q) begin
      if (any_match) begin
        if (beats) load_in = match;
      end else if (!full) begin
        load_in = ~below & {below[DEPTH-2:0], 1'b1};
        load_below = ~below & ~{below[DEPTH-2:0], 1'b1};
      end
    end
  end
  // Each entry takes the claim, or the entry below it, or keeps its own. (The entries are
  // written in one process, top down, each before the one below it changes: the flip-flops of
  // a parallel shift, with a simulator's work in the loop and not in a process per entry.)
  /* verilator lint_off BLKSEQ */
  always_ff @(posedge clk) begin
    if (!rst && c_valid_q) begin
      for (int g = DEPTH - 1; g >= 0; g--) begin
        if (load_in[g]) begin
          x_q[g] = c_x_q;
          x_id_q[g] = c_x_id_q;
          cost_q[g] = c_cost_q;
          tree_q[g] = c_tree_q;
          parent_q[g] = c_parent_q;
          parent_id_q[g] = c_parent_id_q;
        end else if (load_below[g]) begin
          x_q[g] = x_q[g == 0 ? 0 : g - 1];
          x_id_q[g] = x_id_q[g == 0 ? 0 : g - 1];
          cost_q[g] = cost_q[g == 0 ? 0 : g - 1];
          tree_q[g] = tree_q[g == 0 ? 0 : g - 1];
          parent_q[g] = parent_q[g == 0 ? 0 : g - 1];
          parent_id_q[g] = parent_id_q[g == 0 ? 0 : g - 1];
        end
      end
    end
  end
  /* verilator lint_on BLKSEQ */

  assign done = done_q;
  assign overflow = overflow_q;
  assign count = count_q;
  assign rd_x = x_q[rd_index];
  assign rd_x_id = x_id_q[rd_index];
  assign rd_cost = cost_q[rd_index];
  assign rd_tree = tree_q[rd_index];
  assign rd_parent = parent_q[rd_index];
  assign rd_parent_id = parent_id_q[rd_index];

endmodule
