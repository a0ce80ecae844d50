// The Query Identifier (docs/accel/pqr.md): for the neighbour list of the expanding node z it
// reads each entry's point record and NodeState, WIDTH entries a group, and keeps the entries
// that pass PropagatingPoints(z) as valid queries, in input order.
//
// A group issues in a cycle in which entries are offered (in_valid, a prefix of the lanes in
// list order) and no earlier group waits for its data, or that group's data comes back in the
// same cycle: every offered entry is taken (in_ready) and its two reads leave on rd_* (rd_mask
// the lanes): the record, dims words (rd_point_bytes) at point_base + slot * dims * 4, and the
// NodeState, 16 bytes at state_base + slot * 16. The memories answer a group at once, in the
// cycle its last read is back (rsp_valid; per lane rsp_ok, the record words, the state words
// {flags, id, parent, g} from the top). That cycle is the first of the group's CHECK_CYCLES
// (>= 1) compare and output stages; in the last, out_valid carries the group's result: out_mask
// the lanes that pass, each with its slot, cost, record (words from dims on 0) and state. A
// lane whose read failed (!rsp_ok) does not pass. `waiting`: a group waits for its data;
// `draining`: a group is in a compare stage after its data's cycle.
// PropagatingPoints: Unvisited (flags[1:0] == 0) passes; with multi and overriding, so does a
// node of another tree (flags[31:8] != z_tree) with g(n) > g(z) (binary32 compare).
// TREE_FLIP (test only, 0 in the chip) takes z's own tree instead of the others: the
// co-verification test must catch it.
module query_identifier #(
    parameter int WIDTH = 32,
    parameter int MAX_DIMS = 7,
    parameter int CHECK_CYCLES = 1,
    parameter int TREE_FLIP = 0,
    localparam int DW = $clog2(MAX_DIMS + 1),
    localparam int RW = MAX_DIMS * 32
) (
    input  logic                 clk,
    input  logic                 rst,
    input  logic [DW-1:0]        dims,
    input  logic [63:0]          point_base,
    input  logic [63:0]          state_base,
    input  logic                 multi,
    input  logic                 overriding,
    input  logic [31:0]          z_tree,
    input  logic [31:0]          z_g,
    input  logic [WIDTH-1:0]     in_valid,
    input  logic [WIDTH*32-1:0]  in_slot,
    input  logic [WIDTH*32-1:0]  in_cost,
    output logic [WIDTH-1:0]     in_ready,
    output logic                 rd_valid,
    output logic [WIDTH-1:0]     rd_mask,
    output logic [WIDTH*64-1:0]  rd_point_addr,
    output logic [WIDTH*64-1:0]  rd_state_addr,
    output logic [DW+1:0]        rd_point_bytes,
    input  logic                 rsp_valid,
    input  logic [WIDTH-1:0]     rsp_ok,
    input  logic [WIDTH*RW-1:0]  rsp_point,
    input  logic [WIDTH*128-1:0] rsp_state,
    output logic                 out_valid,
    output logic [WIDTH-1:0]     out_mask,
    output logic [WIDTH*32-1:0]  out_slot,
    output logic [WIDTH*32-1:0]  out_cost,
    output logic [WIDTH*RW-1:0]  out_point,
    output logic [WIDTH*128-1:0] out_state,
    output logic                 waiting,
    output logic                 draining
);
  // The group whose reads are out: its lanes, slots and costs.
  logic busy_q;
  logic [WIDTH-1:0] grp_mask_q;
  logic [WIDTH*32-1:0] grp_slot_q, grp_cost_q;

  logic take, issue;
  always_comb begin
    take = rsp_valid && busy_q;
    issue = in_valid[0] && (!busy_q || take);
    in_ready = issue ? in_valid : '0;
    rd_valid = issue;
    rd_mask = in_ready;
    rd_point_bytes = {dims, 2'b00};
    waiting = busy_q;
  end

  // The read addresses: slot * dims by shift and add over the bits of dims.
  always_comb begin
    logic [32+DW-1:0] words;
    for (int j = 0; j < WIDTH; j++) begin
      words = '0;
      for (int b = 0; b < DW; b++)
        if (dims[b]) words = words + ({{DW{1'b0}}, in_slot[j*32+:32]} << b);
      rd_point_addr[j*64+:64] = point_base + {{(30 - DW) {1'b0}}, words, 2'b00};
      rd_state_addr[j*64+:64] = state_base + {28'd0, in_slot[j*32+:32], 4'd0};
    end
  end

  // The compare, in the cycle the group's data is back.
  logic [WIDTH-1:0] pass;
  logic [WIDTH*RW-1:0] rec;
  /* verilator lint_off UNUSEDSIGNAL */
  always_comb begin
    logic [31:0] g, flags;  // flags[7:2] are not the compare's
    logic other;
    for (int j = 0; j < WIDTH; j++) begin
      g = rsp_state[j*128+:32];
      flags = rsp_state[j*128+96+:32];
      other = TREE_FLIP != 0 ? {8'd0, flags[31:8]} == z_tree : {8'd0, flags[31:8]} != z_tree;
      pass[j] = grp_mask_q[j] && rsp_ok[j] &&
                (flags[1:0] == 2'd0 || (multi && overriding && other && arborist_fp32_pkg::fp32_lt(z_g, g)));
      for (int w = 0; w < MAX_DIMS; w++)
        rec[(j*MAX_DIMS+w)*32+:32] = w < {{(32 - DW) {1'b0}}, dims} ? rsp_point[(j*MAX_DIMS+w)*32+:32] : 32'd0;
    end
  end
  /* verilator lint_on UNUSEDSIGNAL */

  always_ff @(posedge clk) begin
    if (rst) begin
      busy_q <= 1'b0;
      grp_mask_q <= '0;
    end else if (issue) begin
      busy_q <= 1'b1;
      grp_mask_q <= in_valid;
      grp_slot_q <= in_slot;
      grp_cost_q <= in_cost;
    end else if (take) begin
      busy_q <= 1'b0;
    end
  end

  // The output stages: the compare's cycle, then CHECK_CYCLES - 1 registers.
  generate
    if (CHECK_CYCLES <= 1) begin : g_out
      always_comb begin
        out_valid = take;
        out_mask = pass;
        out_slot = grp_slot_q;
        out_cost = grp_cost_q;
        out_point = rec;
        out_state = rsp_state;
        draining = 1'b0;
      end
    end else begin : g_pipe
      localparam int S = CHECK_CYCLES - 1;
      logic v_q[S];
      logic [WIDTH-1:0] m_q[S];
      logic [WIDTH*32-1:0] s_q[S], c_q[S];
      logic [WIDTH*RW-1:0] p_q[S];
      logic [WIDTH*128-1:0] st_q[S];
      always_ff @(posedge clk) begin
        if (rst) begin
          for (int s = 0; s < S; s++) v_q[s] <= 1'b0;
        end else begin
          v_q[0] <= take;
          for (int s = 1; s < S; s++) v_q[s] <= v_q[s-1];
        end
        m_q[0] <= pass;
        s_q[0] <= grp_slot_q;
        c_q[0] <= grp_cost_q;
        p_q[0] <= rec;
        st_q[0] <= rsp_state;
        for (int s = 1; s < S; s++) begin
          m_q[s] <= m_q[s-1];
          s_q[s] <= s_q[s-1];
          c_q[s] <= c_q[s-1];
          p_q[s] <= p_q[s-1];
          st_q[s] <= st_q[s-1];
        end
      end
      always_comb begin
        out_valid = v_q[S-1];
        out_mask = m_q[S-1];
        out_slot = s_q[S-1];
        out_cost = c_q[S-1];
        out_point = p_q[S-1];
        out_state = st_q[S-1];
        draining = 1'b0;
        for (int s = 0; s < S; s++)
          if (v_q[s]) draining = 1'b1;
      end
    end
  endgenerate

endmodule
