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
  localparam int CW = $clog2(COMPARE_CYCLES + 1) + 1;

  // The table, a field per array (the entry of a claim: x, x_id, cost, tree, parent, parent_id).
  logic [31:0] x_q [DEPTH], x_id_q [DEPTH], cost_q [DEPTH], tree_q [DEPTH], parent_q [DEPTH], parent_id_q [DEPTH];
  logic [DEPTH-1:0] valid_q;
  logic [$clog2(DEPTH+1)-1:0] count_q;
  logic [CW-1:0] wait_q;
  logic done_q, overflow_q;

  // The table as this claim sees it: empty for a round's first claim.
  logic [DEPTH-1:0] live;
  assign live = in_first ? '0 : valid_q;

  // Per entry: it holds this claim's node; its node is below this claim's (the insertion point
  // is the number of those, the entries being in ascending x_id). The matching entry (at most
  // one: a node has one entry) is muxed out to a single comparator.
  logic [DEPTH-1:0] match, below;
  logic [31:0] m_x, m_cost, m_tree, m_parent, m_parent_id;
  always_comb begin
    m_x = '0;
    m_cost = '0;
    m_tree = '0;
    m_parent = '0;
    m_parent_id = '0;
    for (int i = 0; i < DEPTH; i++) begin
      match[i] = live[i] && x_id_q[i] == in_x_id;
      below[i] = live[i] && x_id_q[i] < in_x_id;
      if (match[i]) begin
        m_x = x_q[i];
        m_cost = cost_q[i];
        m_tree = tree_q[i];
        m_parent = parent_q[i];
        m_parent_id = parent_id_q[i];
      end
    end
  end

  // The incoming claim beats the matching entry (x_id, equal in both, is not compared).
  logic beats;
  always_comb begin
    if (!arborist_fp32_pkg::fp32_eq(in_cost, m_cost)) beats = arborist_fp32_pkg::fp32_lt(in_cost, m_cost);
    else if (in_tree != m_tree) beats = TIE_FLIP != 0 ? in_tree > m_tree : in_tree < m_tree;
    else if (in_parent_id != m_parent_id) beats = in_parent_id < m_parent_id;
    else if (in_parent != m_parent) beats = in_parent < m_parent;
    else beats = in_x < m_x;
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
    // The entry takes the claim, or the entry below it, or keeps its own.
    logic load_in, load_below;
    assign load_in = !rst && in_valid && (any_match ? match[g] && beats : !full && take_new);
    assign load_below = !rst && in_valid && !any_match && !full && !take_new && shift_up;
    localparam int B = g == 0 ? 0 : g - 1;
    always_ff @(posedge clk) begin
      if (load_in) begin
        x_q[g] <= in_x;
        x_id_q[g] <= in_x_id;
        cost_q[g] <= in_cost;
        tree_q[g] <= in_tree;
        parent_q[g] <= in_parent;
        parent_id_q[g] <= in_parent_id;
      end else if (load_below) begin
        x_q[g] <= x_q[B];
        x_id_q[g] <= x_id_q[B];
        cost_q[g] <= cost_q[B];
        tree_q[g] <= tree_q[B];
        parent_q[g] <= parent_q[B];
        parent_id_q[g] <= parent_id_q[B];
      end
    end
  end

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
