// The Commit Arbiter (docs/accel/toolbox.md): the atomic min over one round's relaxation
// claims. Claims stream in one a cycle (in_first marks a round's first, in_last its last) into
// a comparator table kept in ascending x_id: a claim for a node already in the table replaces
// its entry when it beats it (lower cost, then tree, parent_id, parent slot, x slot); a claim
// for a new node is inserted in order, the entries above it shifting up a place. COMPARE_CYCLES
// after the last claim `done` rises for one cycle; the winners are then read out in ascending
// x_id at rd_index (entries 0 .. count - 1). More distinct nodes in a round than DEPTH raise
// `overflow` (sticky until the next round) and drop the claim.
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
  typedef struct packed {
    logic [31:0] x;
    logic [31:0] x_id;
    logic [31:0] cost;
    logic [31:0] tree;
    logic [31:0] parent;
    logic [31:0] parent_id;
  } claim_t;

  localparam int CW = $clog2(COMPARE_CYCLES + 1) + 1;

  claim_t table_q [DEPTH];
  logic [DEPTH-1:0] valid_q;
  logic [$clog2(DEPTH+1)-1:0] count_q;
  logic [CW-1:0] wait_q;
  logic done_q, overflow_q;

  claim_t in_c;
  assign in_c = {in_x, in_x_id, in_cost, in_tree, in_parent, in_parent_id};  // the fields in declaration order

  // a beats b for the same node (x_id, equal in both, is not compared).
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic beats(input claim_t a, input claim_t b);
    if (!arborist_fp32_pkg::fp32_eq(a.cost, b.cost)) beats = arborist_fp32_pkg::fp32_lt(a.cost, b.cost);
    else if (a.tree != b.tree) beats = TIE_FLIP != 0 ? a.tree > b.tree : a.tree < b.tree;
    else if (a.parent_id != b.parent_id) beats = a.parent_id < b.parent_id;
    else if (a.parent != b.parent) beats = a.parent < b.parent;
    else beats = a.x < b.x;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // The table as this claim sees it: empty for a round's first claim.
  logic [DEPTH-1:0] live;
  assign live = in_first ? '0 : valid_q;

  // Per entry: it holds this claim's node; its node is below this claim's (the insertion point
  // is the number of those, the entries being in ascending x_id).
  logic [DEPTH-1:0] match, below;
  always_comb begin
    for (int i = 0; i < DEPTH; i++) begin
      match[i] = live[i] && table_q[i].x_id == in_x_id;
      below[i] = live[i] && table_q[i].x_id < in_x_id;
    end
  end
  logic any_match;
  assign any_match = |match;
  logic full;
  assign full = live[DEPTH-1];

  always_ff @(posedge clk) begin
    done_q <= 1'b0;
    if (rst) begin
      valid_q <= '0;
      count_q <= '0;
      wait_q <= '0;
      overflow_q <= 1'b0;
    end else begin
      if (wait_q != 0) begin
        wait_q <= wait_q - 1'b1;
        if (wait_q == 1) done_q <= 1'b1;
      end
      if (in_valid) begin
        if (in_first) overflow_q <= 1'b0;
        if (!any_match) begin
          if (full) overflow_q <= 1'b1;
          else valid_q <= {live[DEPTH-2:0], 1'b1};
        end
        if (in_first) count_q <= 1;
        else if (!any_match && !full) count_q <= count_q + 1'b1;
        if (in_last) begin
          if (COMPARE_CYCLES == 0) done_q <= 1'b1;
          else wait_q <= COMPARE_CYCLES[CW-1:0];
        end
      end
    end
  end

  // The entries: a claim for a node in the table replaces that entry when it beats it; a new
  // node is inserted where the entries below it end, the ones above shifting up a place.
  for (genvar g = 0; g < DEPTH; g++) begin : g_entry
    logic take_new, shift_up;
    if (g == 0) begin : g_first
      assign take_new = !below[0];
      assign shift_up = 1'b0;
    end else begin : g_rest
      assign take_new = !below[g] && below[g-1];
      assign shift_up = !below[g] && !below[g-1];
    end
    always_ff @(posedge clk) begin
      if (!rst && in_valid) begin
        if (any_match) begin
          if (match[g] && beats(in_c, table_q[g])) table_q[g] <= in_c;
        end else if (!full) begin
          if (take_new) table_q[g] <= in_c;
          else if (shift_up) table_q[g] <= table_q[g == 0 ? 0 : g - 1];
        end
      end
    end
  end

  assign done = done_q;
  assign overflow = overflow_q;
  assign count = count_q;
  claim_t rd_c;
  assign rd_c = table_q[rd_index];
  assign rd_x = rd_c.x;
  assign rd_x_id = rd_c.x_id;
  assign rd_cost = rd_c.cost;
  assign rd_tree = rd_c.tree;
  assign rd_parent = rd_c.parent;
  assign rd_parent_id = rd_c.parent_id;

endmodule
