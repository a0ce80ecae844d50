// The Split Detector, histogram mode (docs/accel/toolbox.md, rtl/README.md): per examined axis a
// fixed-bin occupancy bitset, the longest run of empty bins between two occupied ones (LZR),
// the threshold compare LZR >= T_h, and over the axes in order the widest qualifying run
// (width = float(LZR * w_bin); ties keep the first axis).
// Two sources feed the bitsets. A request (detect): the bin indices of the buffered points,
// POINTS_PER_CYCLE points a cycle for the AXIS_PIPELINES axes of a pass (in_first .. in_last),
// then each pipeline's zero-run scanner reads LZR_BITS bits a cycle; the next pass's bins follow.
// The tracked histograms: per Tree Unit and axis a count per bin, updated one node a cycle
// (upd_*), cleared per unit (clr_*); a decision (dec_start) scans a unit's non-empty bins,
// pass after pass, from its first cycle. `done` rises for one cycle after the last pass; the
// best axis is then on best_*. cfg_* are the request's registers, held through it: cfg_thr per
// axis is the smallest run that qualifies (T_h rounded up; all ones: none), cfg_wbin the bin
// width (binary64), both as the TLM model computes them.
// LZR_OFF_BY_ONE (test only, 0 in the chip) counts one bin too many per run: the
// co-verification test must catch it.
module split_detector #(
    parameter int MAX_BINS = 1024,
    parameter int MAX_DIMS = 7,
    parameter int AXIS_PIPELINES = 4,
    parameter int POINTS_PER_CYCLE = 1,
    parameter int LZR_BITS = 64,
    parameter int UNITS = 8,
    parameter int LZR_OFF_BY_ONE = 0,
    localparam int BW = $clog2(MAX_BINS),
    localparam int DW = $clog2(MAX_DIMS + 1),
    localparam int UW = UNITS > 1 ? $clog2(UNITS) : 1,
    localparam int LW = $clog2(BW + 1)
) (
    input  logic                                      clk,
    input  logic                                      rst,
    input  logic [DW-1:0]                             cfg_dims,
    input  logic [LW-1:0]                             cfg_bins_log2,
    input  logic [MAX_DIMS*32-1:0]                    cfg_thr,
    input  logic [MAX_DIMS*64-1:0]                    cfg_wbin,
    // a request's bins: point k's bin on the pass's axis i at [(k * AXIS_PIPELINES + i) * BW +: BW]
    input  logic                                      in_valid,
    input  logic                                      in_start,
    input  logic                                      in_first,
    input  logic                                      in_last,
    input  logic [POINTS_PER_CYCLE-1:0]               in_point_valid,
    input  logic [POINTS_PER_CYCLE*AXIS_PIPELINES*BW-1:0] in_bin,
    // the tracked histograms
    input  logic                                      upd_valid,
    input  logic [UW-1:0]                             upd_unit,
    input  logic [31:0]                               upd_delta,
    input  logic [MAX_DIMS*BW-1:0]                    upd_bin,
    input  logic                                      clr_valid,
    input  logic [UW-1:0]                             clr_unit,
    input  logic                                      dec_start,
    input  logic [UW-1:0]                             dec_unit,
    input  logic [UW-1:0]                             rd_unit,
    output logic [31:0]                               rd_tracked,
    output logic                                      busy,
    output logic                                      done,
    output logic                                      best_valid,
    output logic [7:0]                                best_dim,
    output logic [31:0]                               best_lzr,
    output logic [31:0]                               best_first,
    output logic [31:0]                               best_width
);
  localparam int P = AXIS_PIPELINES;
  localparam int NCH = (MAX_BINS + LZR_BITS - 1) / LZR_BITS;
  localparam int PADW = NCH * LZR_BITS;
  localparam int CHW = $clog2(NCH + 1);
  localparam int PW = $clog2(MAX_DIMS + 1);

  // The request's occupancy bitsets, one per axis pipeline.
  logic [MAX_BINS-1:0] occ_q [P];
  // The tracked histograms: counts and their non-zero bits per (unit, axis); the units' counts
  // of open nodes. Not traced (the dump would hold every counter).
  /* verilator tracing_off */
  logic [31:0] cnt_q [UNITS*MAX_DIMS*MAX_BINS];
  logic [MAX_DIMS*MAX_BINS-1:0] nz_q [UNITS];
  /* verilator tracing_on */
  logic [31:0] tracked_q [UNITS];

  logic scan_q, tracked_mode_q, done_q;
  logic [UW-1:0] unit_q;
  logic [PW-1:0] pass_q;
  logic [CHW-1:0] chunk_q;
  // Each pipeline's zero-run scanner: a bin seen, the last occupied bin, the run and its first.
  logic [P-1:0] seen_q;
  logic [31:0] prev_q [P], run_q [P], first_q [P];
  logic best_valid_q;
  logic [7:0] best_dim_q;
  logic [31:0] best_lzr_q, best_first_q, best_width_q;

  // The runtime bins (a power of two) and the scanner's chunks per pass.
  logic [31:0] nbins;
  assign nbins = 32'd1 << cfg_bins_log2;
  logic [CHW-1:0] chunks;
  assign chunks = CHW'((nbins + LZR_BITS - 1) / LZR_BITS);

  // This cycle's scan: a scan in progress, or a tracked decision's first cycle.
  logic scanning, cur_tracked;
  logic [UW-1:0] cur_unit;
  logic [PW-1:0] cur_pass;
  logic [CHW-1:0] cur_chunk;
  assign scanning = scan_q || dec_start;
  assign cur_tracked = dec_start ? 1'b1 : tracked_mode_q;
  assign cur_unit = dec_start ? dec_unit : unit_q;
  assign cur_pass = dec_start ? '0 : pass_q;
  assign cur_chunk = dec_start ? '0 : chunk_q;
  logic last_chunk, last_pass;
  assign last_chunk = cur_chunk == chunks - 1'b1;
  assign last_pass = (32'(cur_pass) + 1) * P >= 32'(cfg_dims);

  // Per pipeline: its axis, whether the axis exists, its bits this cycle, the scanner's state
  // after them.
  logic [31:0] axis [P];
  logic [P-1:0] active;
  logic [LZR_BITS-1:0] bits [P];
  logic [P-1:0] seen_n;
  logic [31:0] prev_n [P], run_n [P], first_n [P];
  always_comb begin
    for (int i = 0; i < P; i++) begin
      logic [PADW-1:0] src;
      logic [31:0] b;
      axis[i] = 32'(cur_pass) * P + i;
      active[i] = axis[i] < 32'(cfg_dims);
      src = '0;
      if (cur_tracked) src[MAX_BINS-1:0] = nz_q[cur_unit][(axis[i] % MAX_DIMS) * MAX_BINS +: MAX_BINS];
      else src[MAX_BINS-1:0] = occ_q[i];
      bits[i] = src[32'(cur_chunk) * LZR_BITS +: LZR_BITS];
      // a pass's first chunk starts the scanner afresh
      seen_n[i] = cur_chunk == 0 ? 1'b0 : seen_q[i];
      prev_n[i] = cur_chunk == 0 ? 32'd0 : prev_q[i];
      run_n[i] = cur_chunk == 0 ? 32'd0 : run_q[i];
      first_n[i] = cur_chunk == 0 ? 32'd0 : first_q[i];
      for (int j = 0; j < LZR_BITS; j++) begin
        b = 32'(cur_chunk) * LZR_BITS + j;
        if (bits[i][j] && b < nbins) begin
          if (seen_n[i] && b - prev_n[i] - 1 + LZR_OFF_BY_ONE > run_n[i]) begin
            run_n[i] = b - prev_n[i] - 1 + LZR_OFF_BY_ONE;
            first_n[i] = prev_n[i] + 1;
          end
          prev_n[i] = b;
          seen_n[i] = 1'b1;
        end
      end
    end
  end

  // At a pass's last chunk: its axes in order against the best so far (a tracked decision's
  // first pass starts from none; a request's was cleared by in_start).
  logic best_valid_n;
  logic [7:0] best_dim_n;
  logic [31:0] best_lzr_n, best_first_n, best_width_n;
  always_comb begin
    best_valid_n = dec_start ? 1'b0 : best_valid_q;
    best_dim_n = dec_start ? 8'd0 : best_dim_q;
    best_lzr_n = dec_start ? 32'd0 : best_lzr_q;
    best_first_n = dec_start ? 32'd0 : best_first_q;
    best_width_n = dec_start ? 32'd0 : best_width_q;
    for (int i = 0; i < P; i++) begin
      logic [31:0] thr, width;
      logic [63:0] w;
      thr = cfg_thr[(axis[i] % MAX_DIMS) * 32 +: 32];
      w = cfg_wbin[(axis[i] % MAX_DIMS) * 64 +: 64];
      width = arborist_fp32_pkg::fp32_of_fp64_mul_u32(w, run_n[i]);
      // widths are non-negative: their bit patterns order as their values
      if (active[i] && run_n[i] != 0 && run_n[i] >= thr && width > best_width_n) begin
        best_valid_n = 1'b1;
        best_dim_n = axis[i][7:0];
        best_lzr_n = run_n[i];
        best_first_n = first_n[i];
        best_width_n = width;
      end
    end
  end

  always_ff @(posedge clk) begin
    done_q <= 1'b0;
    if (rst) begin
      scan_q <= 1'b0;
      tracked_mode_q <= 1'b0;
      best_valid_q <= 1'b0;
      for (int u = 0; u < UNITS; u++) tracked_q[u] <= '0;
    end else begin
      if (in_valid) begin
        for (int i = 0; i < P; i++) begin
          logic [MAX_BINS-1:0] o;
          o = in_first ? '0 : occ_q[i];
          for (int k = 0; k < POINTS_PER_CYCLE; k++)
            if (in_point_valid[k]) o[in_bin[(k * P + i) * BW +: BW]] = 1'b1;
          occ_q[i] <= o;
        end
        if (in_start) pass_q <= '0;
        if (in_last) begin
          scan_q <= 1'b1;
          tracked_mode_q <= 1'b0;
          chunk_q <= '0;
        end
      end
      // A request or a tracked decision starts from none (a decision's last chunk may be this one).
      if ((in_valid && in_start) || dec_start) begin
        best_valid_q <= 1'b0;
        best_dim_q <= '0;
        best_lzr_q <= '0;
        best_first_q <= '0;
        best_width_q <= '0;
      end
      if (scanning) begin
        unit_q <= cur_unit;
        tracked_mode_q <= cur_tracked;
        for (int i = 0; i < P; i++) begin
          seen_q[i] <= seen_n[i];
          prev_q[i] <= prev_n[i];
          run_q[i] <= run_n[i];
          first_q[i] <= first_n[i];
        end
        if (!last_chunk) begin
          scan_q <= 1'b1;
          pass_q <= cur_pass;
          chunk_q <= cur_chunk + 1'b1;
        end else begin
          best_valid_q <= best_valid_n;
          best_dim_q <= best_dim_n;
          best_lzr_q <= best_lzr_n;
          best_first_q <= best_first_n;
          best_width_q <= best_width_n;
          chunk_q <= '0;
          pass_q <= cur_pass + 1'b1;
          // a request's next pass waits for its bins; a tracked decision scans on
          scan_q <= !last_pass && cur_tracked;
          if (last_pass) done_q <= 1'b1;
        end
      end
      if (upd_valid) tracked_q[upd_unit] <= tracked_q[upd_unit] + upd_delta;
      if (clr_valid) tracked_q[clr_unit] <= '0;
    end
  end

  // The tracked counts: one node's bins a cycle (every axis at once). A unit's clear (clr_valid)
  // takes MAX_BINS cycles, one bin of every axis a cycle (busy meanwhile).
  logic clearing_q;
  logic [UW-1:0] clr_unit_q;
  logic [BW-1:0] clr_bin_q;
  /* verilator lint_off UNUSEDSIGNAL */
  always_ff @(posedge clk) begin
    if (rst) begin
      clearing_q <= 1'b0;
    end else if (clr_valid) begin
      clearing_q <= 1'b1;
      clr_unit_q <= clr_unit;
      clr_bin_q <= '0;
      nz_q[clr_unit] <= '0;
    end else if (clearing_q) begin
      for (int d = 0; d < MAX_DIMS; d++) cnt_q[(32'(clr_unit_q) * MAX_DIMS + d) * MAX_BINS + 32'(clr_bin_q)] <= '0;
      clr_bin_q <= clr_bin_q + 1'b1;
      if (32'(clr_bin_q) == MAX_BINS - 1) clearing_q <= 1'b0;
    end else if (upd_valid) begin
      for (int d = 0; d < MAX_DIMS; d++) begin
        if (d < 32'(cfg_dims)) begin
          logic [31:0] c;
          int idx;
          idx = (32'(upd_unit) * MAX_DIMS + d) * MAX_BINS + 32'(upd_bin[d * BW +: BW]);
          c = cnt_q[idx] + upd_delta;
          cnt_q[idx] <= c;
          nz_q[upd_unit][d * MAX_BINS + 32'(upd_bin[d * BW +: BW])] <= c != 0;
        end
      end
    end
  end
  /* verilator lint_on UNUSEDSIGNAL */

  assign rd_tracked = tracked_q[rd_unit];
  assign busy = scan_q || clearing_q;
  assign done = done_q;
  assign best_valid = best_valid_q;
  assign best_dim = best_dim_q;
  assign best_lzr = best_lzr_q;
  assign best_first = best_first_q;
  assign best_width = best_width_q;

endmodule
