// The Look-ahead Planning Engine's reorder buffer, one per Tree Unit (docs/accel/lpe.md): a
// circular buffer of DEPTH entries (z's slot and g(z), 32 bits each, and a READY bit) indexed by
// sequence number modulo DEPTH. The head h_seq (64 bits) is the oldest entry not committed; count
// entries follow it, so the tail t_seq = h_seq + count is the next to allocate. h_idx is h_seq's
// index (h_seq mod DEPTH, kept as a counter: DEPTH need not be a power of two).
//
// One request a cycle, none while a flush runs (busy):
//   bg_valid  a query: empty, h_seq = 0, L = min(bg_lookahead, DEPTH - 1).
//   al_valid  issue: al_ok when count = 0 or count - 1 < L (the paper's t_seq - h_seq < L with
//             t_seq the youngest entry's); then z, g enter the tail entry, ISSUED (al_wrap: its
//             index wrapped past the ring's end).
//   mr_valid  complete: mr_ok when h_seq <= mr_seq < t_seq; that entry becomes READY.
//   cm_valid  commit: cm_ok when cm_seq is h_seq and the head is READY (the in-order commit
//             check); the head advances.
//   vl_valid  the commit stage's head read: vl_done VALIDATE_CYCLES cycles later with the head
//             as it was at the request (vl_hit: there was one).
//   fl_valid  mismatch handling from fl_seq: fl_ok when h_seq <= fl_seq <= t_seq (fl_none: fl_seq
//             is t_seq, nothing to do). The entries fl_seq..t_seq-1 leave on fo_* in sequence
//             order, each FLUSH_CYCLES cycles after the request or the previous one's fo_ack; the
//             ack of the last rewinds the tail to fl_seq (fl_done). fo_abort ends a flush with
//             the buffer as it was.
// The read port (rd_seq -> rd_hit, rd_z, rd_g, rd_is_ready) and the occupancy are combinational.
// OFF_BY_ONE (test only, 0 in the chip) lets issue allocate L + 1 entries beyond the head: the
// co-verification test must catch it.
module reorder_buffer #(
    parameter int DEPTH = 16,
    parameter int VALIDATE_CYCLES = 1,
    parameter int FLUSH_CYCLES = 1,
    parameter int OFF_BY_ONE = 0,
    localparam int IW = $clog2(DEPTH),
    localparam int CW = $clog2(DEPTH + 1),
    localparam int VW = $clog2(VALIDATE_CYCLES + 1),
    localparam int FW = $clog2(FLUSH_CYCLES + 1),
    localparam int DEPTH_M1 = DEPTH - 1,
    localparam int VALIDATE_M1 = VALIDATE_CYCLES - 1,
    localparam int FLUSH_M1 = FLUSH_CYCLES - 1
) (
    input  logic          clk,
    input  logic          rst,
    input  logic          bg_valid,
    input  logic [31:0]   bg_lookahead,
    output logic [63:0]   h_seq,
    output logic [63:0]   t_seq,
    output logic [CW-1:0] count,
    output logic          can_issue,
    output logic          busy,
    input  logic [63:0]   rd_seq,
    output logic          rd_hit,
    output logic [31:0]   rd_z,
    output logic [31:0]   rd_g,
    output logic          rd_is_ready,
    input  logic          al_valid,
    input  logic [31:0]   al_z,
    input  logic [31:0]   al_g,
    output logic          al_ok,
    output logic          al_wrap,
    input  logic          mr_valid,
    input  logic [63:0]   mr_seq,
    output logic          mr_ok,
    input  logic          cm_valid,
    input  logic [63:0]   cm_seq,
    output logic          cm_ok,
    input  logic          vl_valid,
    output logic          vl_done,
    output logic          vl_hit,
    output logic [63:0]   vl_seq,
    output logic [31:0]   vl_z,
    output logic [31:0]   vl_g,
    output logic          vl_is_ready,
    input  logic          fl_valid,
    input  logic [63:0]   fl_seq,
    output logic          fl_ok,
    output logic          fl_none,
    output logic          fo_valid,
    output logic [63:0]   fo_seq,
    output logic [31:0]   fo_z,
    output logic [31:0]   fo_g,
    output logic          fo_is_ready,
    input  logic          fo_ack,
    input  logic          fo_abort,
    output logic          fl_done
);
  logic [31:0] z_q[DEPTH];
  logic [31:0] g_q[DEPTH];
  logic [DEPTH-1:0] ready_q;
  logic [63:0] h_seq_q;
  logic [CW-1:0] count_q, look_q;
  logic [IW-1:0] h_idx_q;

  // h_idx + off modulo DEPTH (off <= DEPTH).
  function automatic logic [IW-1:0] idx_at(input logic [IW-1:0] base, input logic [CW-1:0] off);
    logic [CW:0] s;
    s = {{(CW + 1 - IW) {1'b0}}, base} + {1'b0, off};
    if (s >= DEPTH[CW:0]) s = s - DEPTH[CW:0];
    idx_at = s[IW-1:0];
  endfunction

  // The offset of `seq` from the head, and whether it lies in [h_seq, h_seq + limit).
  function automatic logic in_window(input logic [63:0] seq, input logic [63:0] head, input logic [CW:0] limit);
    logic [63:0] off;
    off = seq - head;
    in_window = off < {{(63 - CW) {1'b0}}, limit};
  endfunction

  logic [IW-1:0] t_idx;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [63:0] rd_off, mr_off, fl_off;  // their low bits index the ring
  /* verilator lint_on UNUSEDSIGNAL */
  logic [IW-1:0] rd_idx, mr_idx;
  logic [CW-1:0] beyond;
  always_comb begin
    h_seq = h_seq_q;
    t_seq = h_seq_q + {{(64 - CW) {1'b0}}, count_q};
    count = count_q;
    t_idx = idx_at(h_idx_q, count_q);
    beyond = count_q - 1'b1;
    if (OFF_BY_ONE != 0) can_issue = count_q == '0 || beyond <= look_q;
    else can_issue = count_q == '0 || beyond < look_q;
    rd_off = rd_seq - h_seq_q;
    rd_hit = in_window(rd_seq, h_seq_q, {1'b0, count_q});
    rd_idx = idx_at(h_idx_q, rd_off[CW-1:0]);
    rd_z = z_q[rd_idx];
    rd_g = g_q[rd_idx];
    rd_is_ready = ready_q[rd_idx];
    mr_off = mr_seq - h_seq_q;
    mr_idx = idx_at(h_idx_q, mr_off[CW-1:0]);
    fl_off = fl_seq - h_seq_q;
  end

  // Validate: the head captured at the request, out VALIDATE_CYCLES cycles later.
  logic vl_pend_q;
  logic [VW-1:0] vl_wait_q;
  logic vl_hit_q, vl_is_ready_q;
  logic [63:0] vl_seq_q;
  logic [31:0] vl_z_q, vl_g_q;

  // Flush: the next entry to hand back (its sequence number and index), the entries kept below
  // the flush point, the cycles to wait before the next hand-back.
  logic fl_busy_q;
  logic [63:0] fl_cur_q;
  logic [IW-1:0] fl_idx_q;
  logic [CW-1:0] fl_keep_q;
  logic [FW-1:0] fl_wait_q;
  logic fl_last;

  always_comb begin
    busy = fl_busy_q;
    al_ok = al_valid && !fl_busy_q && can_issue;
    al_wrap = t_idx == '0 && h_seq_q + {{(64 - CW) {1'b0}}, count_q} != 64'd0;
    mr_ok = mr_valid && !fl_busy_q && in_window(mr_seq, h_seq_q, {1'b0, count_q});
    cm_ok = cm_valid && !fl_busy_q && count_q != '0 && cm_seq == h_seq_q && ready_q[h_idx_q];
    fl_ok = fl_valid && !fl_busy_q && in_window(fl_seq, h_seq_q, {1'b0, count_q} + 1'b1);
    fl_none = fl_ok && fl_off[CW-1:0] == count_q;
    vl_done = vl_pend_q && vl_wait_q == '0;
    vl_hit = vl_hit_q;
    vl_seq = vl_seq_q;
    vl_z = vl_z_q;
    vl_g = vl_g_q;
    vl_is_ready = vl_is_ready_q;
    fo_valid = fl_busy_q && fl_wait_q == '0;
    fo_seq = fl_cur_q;
    fo_z = z_q[fl_idx_q];
    fo_g = g_q[fl_idx_q];
    fo_is_ready = ready_q[fl_idx_q];
    fl_last = fl_cur_q + 64'd1 == t_seq;
    fl_done = fo_valid && fo_ack && !fo_abort && fl_last;
  end

  always_ff @(posedge clk) begin
    if (rst) begin
      h_seq_q <= '0;
      count_q <= '0;
      look_q <= '0;
      h_idx_q <= '0;
      ready_q <= '0;
      vl_pend_q <= 1'b0;
      vl_wait_q <= '0;
      fl_busy_q <= 1'b0;
      fl_wait_q <= '0;
    end else begin
      if (vl_pend_q) begin
        if (vl_wait_q == '0) vl_pend_q <= 1'b0;
        else vl_wait_q <= vl_wait_q - 1'b1;
      end
      if (fl_busy_q) begin
        if (fo_abort) fl_busy_q <= 1'b0;
        else if (fl_wait_q != '0) fl_wait_q <= fl_wait_q - 1'b1;
        else if (fo_ack) begin
          if (fl_last) begin
            fl_busy_q <= 1'b0;
            count_q <= fl_keep_q;
          end else begin
            fl_cur_q <= fl_cur_q + 64'd1;
            fl_idx_q <= idx_at(fl_idx_q, {{(CW - 1) {1'b0}}, 1'b1});
            fl_wait_q <= FLUSH_M1[FW-1:0];
          end
        end
      end else if (bg_valid) begin
        h_seq_q <= '0;
        count_q <= '0;
        h_idx_q <= '0;
        ready_q <= '0;
        look_q <= bg_lookahead >= DEPTH ? DEPTH_M1[CW-1:0] : bg_lookahead[CW-1:0];
      end else if (fl_ok && !fl_none) begin
        fl_busy_q <= 1'b1;
        fl_cur_q <= fl_seq;
        fl_idx_q <= idx_at(h_idx_q, fl_off[CW-1:0]);
        fl_keep_q <= fl_off[CW-1:0];
        fl_wait_q <= FLUSH_M1[FW-1:0];
      end else if (vl_valid) begin
        vl_pend_q <= 1'b1;
        vl_wait_q <= VALIDATE_M1[VW-1:0];
        vl_hit_q <= count_q != '0;
        vl_seq_q <= h_seq_q;
        vl_z_q <= z_q[h_idx_q];
        vl_g_q <= g_q[h_idx_q];
        vl_is_ready_q <= ready_q[h_idx_q];
      end else if (cm_ok) begin
        h_seq_q <= h_seq_q + 64'd1;
        count_q <= count_q - 1'b1;
        h_idx_q <= idx_at(h_idx_q, {{(CW - 1) {1'b0}}, 1'b1});
      end else if (mr_ok) begin
        ready_q[mr_idx] <= 1'b1;
      end else if (al_ok) begin
        z_q[t_idx] <= al_z;
        g_q[t_idx] <= al_g;
        ready_q[t_idx] <= 1'b0;
        count_q <= count_q + 1'b1;
      end
    end
  end
endmodule
