// A Bucket Unit's distance datapath (docs/accel/kdtree.md, rtl/README.md): a bucket's points
// against the query, in slot order, each kept when dist2 <= r2 and its slot is not `exclude`,
// with its distance sqrt(dist2), all in binary32 as Metric<float>::dist2 and sqrtf compute them.
// `cfg_load` takes the query's configuration (D, the periodic axes with their period and half
// period, r2). `start` (cycle 0 of a bucket) gives its point count, first slot, excluded slot
// and query. A point is taken in a cycle with `in_valid` and `in_ready` (no point in its beats)
// and runs ceil(D / DIMS_PER_CYCLE) beats of POINT_II cycles from that cycle on: per beat, lane
// j takes axis beat * DIMS_PER_CYCLE + j (below D): diff = |q - p| (fp32_add, sign cleared), on
// a periodic axis period - diff when diff > half period (Metric::axis_diff), then
// d2 = d2 + diff * diff lane after lane (the model's order, from d2 = +0). The end of its last
// beat puts its d2 in stage 1 of a pipeline of PIPELINE stages; stage 2 takes stage 1's radius
// compare (fp32_le), exclude compare and square root (fp32_sqrt), the others carry them: its
// result is out (`out_valid`, `out_keep`, `out_slot`, `out_dist`) PIPELINE - 1 cycles after the
// cycle its beats end in. The bucket ends in the
// first cycle in which every point has been through its beats and `in_end` is high (its last
// line is in: a line may bring no point); `done` is high PIPELINE - 1 cycles after that cycle,
// with the last result when that line was in before the last point's beats ended.
// PIPELINE is at least 2. LE_FLIP (test only, 0 in the chip) compares d2 < r2: the
// co-verification test must catch it.
module bucket_datapath #(
    parameter int DIMS_PER_CYCLE = 4,
    parameter int MAX_DIMS = 7,
    parameter int POINT_II = 1,
    parameter int PIPELINE = 4,
    parameter int LE_FLIP = 0
) (
    input  logic                  clk,
    input  logic                  rst,
    // the query's configuration
    input  logic                  cfg_load,
    input  logic [3:0]            cfg_dims,
    input  logic [MAX_DIMS-1:0]   cfg_wrap,
    input  logic [MAX_DIMS*32-1:0] cfg_period,
    input  logic [MAX_DIMS*32-1:0] cfg_half,
    input  logic [31:0]           cfg_r2,
    // a bucket
    input  logic                  start,
    input  logic [31:0]           count,
    input  logic [31:0]           begin_slot,
    input  logic [31:0]           exclude,
    input  logic [MAX_DIMS*32-1:0] q,
    // its points, in slot order (axis a in bits 32 a + 31 .. 32 a)
    input  logic                  in_valid,
    input  logic [MAX_DIMS*32-1:0] in_point,
    output logic                  in_ready,
    input  logic                  in_end,  // the bucket's last line is in

    // one result a point, in slot order
    output logic                  out_valid,
    output logic                  out_keep,
    output logic [31:0]           out_slot,
    output logic [31:0]           out_dist,
    output logic                  done,
    output logic                  busy
);
  localparam int L = DIMS_PER_CYCLE;
  localparam int IW = $clog2(POINT_II + 1);
  localparam int CW = $clog2(PIPELINE + 1) + 1;
  localparam int IIM1 = POINT_II - 1;
  localparam int P = PIPELINE;
  localparam logic [31:0] kSign = 32'h8000_0000;

  // The query's configuration.
  logic [3:0] dims_q;
  logic [3:0] beats_q;  // ceil(D / L)
  logic [MAX_DIMS-1:0] wrap_q;
  logic [MAX_DIMS*32-1:0] period_q, half_q;
  logic [31:0] r2_q;
  // The bucket: its query, count, excluded slot, the next point's slot and index.
  logic [MAX_DIMS*32-1:0] q_q;
  logic [31:0] count_q, excl_q, next_slot_q, taken_q;
  // The point in its beats: its record, slot, beat, cycle in the beat, d2 so far.
  logic act_q, excl_pt_q;
  logic [MAX_DIMS*32-1:0] pt_q;
  logic [31:0] slot_q, d2_q;
  logic [3:0] beat_q;
  logic [IW-1:0] ii_q;
  // The pipeline: stage k (1..P) in bit k - 1 (slot: word k - 1); stage 1's d2 is d2_q, the
  // others hold the keep bit and the distance (word k - 2).
  logic [P-1:0] sv_q, skeep_q;
  logic sexcl_q;  // stage 1: the point is the excluded slot
  logic [P*32-1:0] sslot_q;
  logic [(P-1)*32-1:0] sdist_q;
  logic marked_q;       // the bucket has ended
  logic [CW-1:0] cd_q;  // from the bucket's end: the countdown to done

  // This cycle's bucket and point: the start's inputs in cycle 0, a point taken this cycle.
  logic take;
  logic [MAX_DIMS*32-1:0] q_c, pt_c;
  logic [31:0] count_c, excl_c, slot_c, taken_c;
  logic [3:0] beat_c;
  logic [IW-1:0] ii_c;
  logic excl_pt_c, working;
  assign in_ready = !act_q;
  assign take = in_valid && !act_q;
  assign q_c = start ? q : q_q;
  assign count_c = start ? count : count_q;
  assign excl_c = start ? exclude : excl_q;
  assign taken_c = start ? 32'd0 : taken_q;
  assign slot_c = take ? (start ? begin_slot : next_slot_q) : slot_q;
  assign pt_c = take ? in_point : pt_q;
  assign beat_c = take ? 4'd0 : beat_q;
  assign ii_c = take ? '0 : ii_q;
  assign excl_pt_c = take ? slot_c == excl_c : excl_pt_q;
  assign working = take || act_q;

  logic [15:0] wrap16;
  assign wrap16 = {{(16 - MAX_DIMS) {1'b0}}, wrap_q};
  logic beat_end, point_end;
  assign beat_end = working && ii_c == IIM1[IW-1:0];
  assign point_end = beat_end && beat_c == beats_q - 4'd1;

  // The bucket's end: every point through its beats, its last line in.
  logic end_now;
  logic [CW-1:0] cd_c;
  assign end_now = in_end && !act_q && taken_c == count_c && (start || !marked_q);
  assign cd_c = end_now ? P[CW-1:0] : cd_q;

  logic keep1;  // stage 1's point is a neighbour: within the radius, not the excluded slot
  assign keep1 = (LE_FLIP != 0 ? arborist_fp32_pkg::fp32_lt(d2_q, r2_q) : arborist_fp32_pkg::fp32_le(d2_q, r2_q)) &&
                 !sexcl_q;

  always_ff @(posedge clk) begin
    if (rst) begin
      act_q <= 1'b0;
      sv_q <= '0;
      cd_q <= '0;
      marked_q <= 1'b1;
      dims_q <= 4'd1;
      beats_q <= 4'd1;
    end else begin
      if (cfg_load) begin
        dims_q <= cfg_dims;
        beats_q <= (cfg_dims + L[3:0] - 4'd1) / L[3:0];
        wrap_q <= cfg_wrap;
        period_q <= cfg_period;
        half_q <= cfg_half;
        r2_q <= cfg_r2;
      end
      if (start) begin
        q_q <= q;
        count_q <= count;
        excl_q <= exclude;
      end
      if (take) begin
        next_slot_q <= slot_c + 32'd1;
        taken_q <= taken_c + 32'd1;
      end else if (start) begin
        next_slot_q <= begin_slot;
        taken_q <= 32'd0;
      end
      cd_q <= cd_c != '0 ? cd_c - 1'b1 : '0;
      if (start || end_now) marked_q <= end_now;
      // The beats.
      if (working) begin
        pt_q <= pt_c;
        slot_q <= slot_c;
        excl_pt_q <= excl_pt_c;
        if (!beat_end) begin
          ii_q <= ii_c + 1'b1;
          beat_q <= beat_c;
          act_q <= 1'b1;
        end else if (!point_end) begin
          ii_q <= '0;
          beat_q <= beat_c + 4'd1;
          act_q <= 1'b1;
        end else begin
          act_q <= 1'b0;
        end
      end
      // The pipeline: stage 1 from the beats (its d2 in d2_q), stage 2 from stage 1's radius and
      // exclude compares and square root, then a shift.
      sv_q[0] <= point_end;
      skeep_q[0] <= 1'b0;
      sexcl_q <= excl_pt_c;
      sslot_q[31:0] <= slot_c;
      // The square root takes only a kept point (its operand isolated otherwise: a dropped point's
      // distance is 0, and nobody reads it). Two conditions, not an if/else: Verilator folds
      // that into a root computed for every point.
      if (sv_q[0]) skeep_q[1] <= keep1;
      if (sv_q[0] && keep1) sdist_q[31:0] <= arborist_fp32_pkg::fp32_sqrt(d2_q);
      if (sv_q[0] && !keep1) sdist_q[31:0] <= 32'd0;
      for (int k = 1; k < P; k++) begin
        sv_q[k] <= sv_q[k-1];
        sslot_q[32*k+:32] <= sslot_q[32*(k-1)+:32];
        if (k >= 2) begin
          skeep_q[k] <= skeep_q[k-1];
          sdist_q[32*(k-1)+:32] <= sdist_q[32*(k-2)+:32];
        end
      end
    end
  end

  // A beat's sum at its end: the next beat's start, and after the last beat stage 1's d2. Lane j
  // takes axis beat * L + j (below D) and adds its square to the sum in lane order. (Computed
  // in the edge's process, the lanes reading the registers in place: a simulator evaluates it
  // once a beat, and only the lanes below D.)
  always_ff @(posedge clk) begin : p_beat
    logic [31:0] acc, diff;
    logic [3:0] axis;
    if (!rst && beat_end) begin
      acc = beat_c == 4'd0 ? 32'd0 : d2_q;
      for (int j = 0; j < L; j++) begin
        axis = beat_c * L[3:0] + j[3:0];
        if (axis < dims_q) begin
          diff = arborist_fp32_pkg::fp32_add(q_c[32*axis+:32], pt_c[32*axis+:32] ^ kSign) & ~kSign;
          if (wrap16[axis] && arborist_fp32_pkg::fp32_lt(half_q[32*axis+:32], diff))
            diff = arborist_fp32_pkg::fp32_add(period_q[32*axis+:32], diff ^ kSign);
          acc = arborist_fp32_pkg::fp32_add(acc, arborist_fp32_pkg::fp32_mul(diff, diff));
        end
      end
      d2_q <= acc;
    end
  end

  assign out_keep = skeep_q[P-1];
  assign out_dist = sdist_q[32*(P-2)+:32];
  assign out_valid = sv_q[P-1];
  assign out_slot = sslot_q[32*(P-1)+:32];
  assign done = cd_c == {{(CW - 1) {1'b0}}, 1'b1};
  assign busy = act_q || sv_q != '0 || cd_q != '0;

endmodule
