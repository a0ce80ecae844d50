// A 2D Collision Detection Unit (docs/accel/collision.md, rtl/README.md): one state or edge
// request on a 2D grid, answered with one bit, exactly as the golden rule computes it
// (collision_semantics.hpp grid_state_valid, traversal.hpp traverse_cells<2>): the binary32
// endpoints converted to binary64 exactly, every operation binary64 (arborist_fp64_pkg) in the
// rule's order. A state is valid when it is inside [0, W) x [0, H) and its cell floor(q) is
// free; an edge when both endpoints are valid states and every cell of its supercover traversal
// is (the cells around a crossing through a corner too: the x-stepped one, then the y-stepped).
//
// Timing: the request's stages, each a fixed number of cycles (the parameters, the TLM model's
// Config), run one after the other: take the request (REQUEST_CYCLES), check a state
// (STATE_CHECK_CYCLES: bounds compare and floor), step to a cell (STEP_CYCLES), the traversal's
// setup (SETUP_CYCLES: the deltas, 1 / delta and t_max of each axis, four divisions on one
// divider, one a cycle), the response (RESPONSE_CYCLES). A stage that starts in cycle E ends
// with its event in cycle E + cycles, the first cycle of the next stage. A cell's test (the
// event of its step) reads the cell's byte from the line buffer (one aligned LINE_BYTES row of
// the map, kept from request to request until `clear`) in that cycle, or else issues a read of
// the row (rd_valid, rd_addr) and waits; the row comes back in the cycle its read completes
// (rsp_valid: rsp_err, or rsp_data), which is the test's cycle (the issue's own for a read
// refused at once). A cell outside the map is
// blocked without a read. `done` rises in the cycle the response stage ends; `valid`, `err`
// and the cell counts hold until the next start. With map_ok low (a map read answered an error
// since configure(), the TLM model's sticky status) a request is taken and answered invalid.
// LINE_BYTES is a power of two >= 2; every stage takes at least one cycle, the setup at least
// four (its divisions). NO_SUPERCOVER (test only, 0 in the chip) steps through a corner without testing the two cells
// beside it: the co-verification test must catch it.
module collision_unit_2d #(
    parameter int LINE_BYTES = 8,
    parameter int REQUEST_CYCLES = 1,
    parameter int RESPONSE_CYCLES = 1,
    parameter int STATE_CHECK_CYCLES = 1,
    parameter int SETUP_CYCLES = 4,
    parameter int STEP_CYCLES = 1,
    parameter int NO_SUPERCOVER = 0
) (
    input  logic                    clk,
    input  logic                    rst,
    input  logic                    clear,     // configure(): the line buffer emptied
    // a request
    input  logic                    start,
    input  logic                    is_edge,   // an edge a -> b, else the state a
    input  logic                    map_ok,
    input  logic [31:0]             a_x,
    input  logic [31:0]             a_y,
    input  logic [31:0]             b_x,
    input  logic [31:0]             b_y,
    input  logic [31:0]             dim_x,     // MAP_DIM0 (W)
    input  logic [31:0]             dim_y,     // MAP_DIM1 (H)
    // the map-memory row read
    output logic                    rd_valid,
    output logic [63:0]             rd_addr,
    input  logic                    rsp_valid,
    input  logic                    rsp_err,
    input  logic [LINE_BYTES*8-1:0] rsp_data,
    // the answer
    output logic                    busy,
    output logic                    done,
    output logic                    valid,
    output logic                    err,
    // the cell whose test starts this cycle, and the cells tested so far
    output logic                    test_valid,
    output logic [63:0]             test_x,
    output logic [63:0]             test_y,
    output logic [31:0]             n_inside,
    output logic [31:0]             n_outside,
    output logic [31:0]             n_hits
);
  localparam int OW = $clog2(LINE_BYTES);
  localparam int RQ = REQUEST_CYCLES - 1, RS = RESPONSE_CYCLES - 1, SC = STATE_CHECK_CYCLES - 1;
  localparam int SU = SETUP_CYCLES - 1, ST = STEP_CYCLES - 1;
  localparam logic [63:0] kOne = 64'h3FF0_0000_0000_0000, kMinusOne = 64'hBFF0_0000_0000_0000;
  localparam logic [63:0] kInf = 64'h7FF0_0000_0000_0000, kZero = 64'd0;
  // stages
  localparam logic [2:0] sIdle = 3'd0, sReq = 3'd1, sCheck = 3'd2, sSetup = 3'd3, sStep = 3'd4, sWait = 3'd5,
                         sResp = 3'd6;
  // what the cell under test is
  localparam logic [2:0] pA = 3'd0, pB = 3'd1, pFirst = 3'd2, pSide1 = 3'd3, pSide2 = 3'd4, pCell = 3'd5,
                         pLast = 3'd6;

  logic [2:0] st_q, ph_q;
  logic [15:0] cnt_q;
  logic edge_q, ok_q, valid_q, err_q;
  logic [31:0] ax_q, ay_q, bx_q, by_q, dimx_q, dimy_q;
  logic [63:0] cx_q, cy_q, lx_q, ly_q, tx_q, ty_q, rem_q;
  logic px_q, nx_q, py_q, ny_q;  // the step of each axis: +1, -1 (or 0)
  logic [63:0] tmx_q, tmy_q, tdx_q, tdy_q;
  logic [LINE_BYTES*8-1:0] line_q;
  logic [63:0] tag_q;
  logic tagv_q;
  logic [31:0] n_in_q, n_out_q, n_hit_q;

  logic event_now;
  assign event_now = st_q != sIdle && st_q != sWait && cnt_q == 16'd0;

  // ---- The cell under test: inside the map?, its row, its byte --------------------------------
  logic outside, hit;
  logic [63:0] index, row;
  logic [OW-1:0] off;
  assign outside = tx_q[63] || ty_q[63] || tx_q >= {32'd0, dimx_q} || ty_q >= {32'd0, dimy_q};
  assign index = {32'd0, ty_q[31:0]} * {32'd0, dimx_q} + {32'd0, tx_q[31:0]};
  assign row = {index[63:OW], {OW{1'b0}}};
  assign off = index[OW-1:0];
  assign hit = tagv_q && tag_q == row;

  logic step_test, rsp_test;  // a test decided from the line buffer or outside / from a row read back
  assign step_test = st_q == sStep && cnt_q == 16'd0;
  assign rsp_test = rsp_valid && (st_q == sWait || rd_valid);
  assign rd_valid = step_test && !outside && !hit;
  assign rd_addr = row;

  logic decided, blocked, read_err;
  always_comb begin
    decided = 1'b0;
    blocked = 1'b0;
    read_err = 1'b0;
    if (step_test && (outside || hit)) begin
      decided = 1'b1;
      blocked = outside || line_q[{off, 3'b000}+:8] != 8'd0;
    end else if (rsp_test) begin
      decided = 1'b1;
      read_err = rsp_err;
      blocked = rsp_err || rsp_data[{off, 3'b000}+:8] != 8'd0;
    end
  end

  // The steps of each axis, and the setup's cycle.
  logic [63:0] sx, sy;
  assign sx = px_q ? 64'd1 : nx_q ? {64{1'b1}} : 64'd0;
  assign sy = py_q ? 64'd1 : ny_q ? {64{1'b1}} : 64'd0;
  logic [15:0] ss;
  assign ss = SU[15:0] - cnt_q;

  function automatic logic [63:0] absdiff(input logic [63:0] x, input logic [63:0] y);
    absdiff = $signed(x) >= $signed(y) ? x - y : y - x;
  endfunction

  // The datapaths are operations on their stage's registers, computed in the stage's branch of
  // the clock process (a simulator evaluates each only in the cycles its stage uses it):
  // - the state check: inside [0, W) x [0, H), the cell floor(q);
  // - the setup: one axis's 1 / delta or t_max a cycle (x then y), on one divider: t_max =
  //   (cell + 1 - a) / delta, or (a - cell) / -delta; t_delta = 1 / delta, or -1 / delta;
  // - the traversal's next cell: the lowest t_max, the axes tied at it.
  always_ff @(posedge clk) begin : p_unit
    logic [63:0] qx, qy, fx, fy, wd, hd;
    logic in_space;
    logic axis_y, pos, neg;
    logic [63:0] ua, ub, uc, delta, cf, cf1, num_t, num, den, setup_val;
    logic [63:0] t1, t, tmx_add, tmy_add;
    logic in_range, tie_x, tie_y;
    if (rst) begin
      st_q <= sIdle;
      cnt_q <= 16'd0;
      tagv_q <= 1'b0;
      valid_q <= 1'b0;
      err_q <= 1'b0;
      n_in_q <= 32'd0;
      n_out_q <= 32'd0;
      n_hit_q <= 32'd0;
    end else begin
      if (clear) tagv_q <= 1'b0;
      if (cnt_q != 16'd0) cnt_q <= cnt_q - 16'd1;
      if (start) begin
        st_q <= sReq;
        cnt_q <= RQ[15:0];
        edge_q <= is_edge;
        ok_q <= map_ok;
        ax_q <= a_x;
        ay_q <= a_y;
        bx_q <= b_x;
        by_q <= b_y;
        dimx_q <= dim_x;
        dimy_q <= dim_y;
        valid_q <= 1'b0;
        err_q <= 1'b0;
        n_in_q <= 32'd0;
        n_out_q <= 32'd0;
        n_hit_q <= 32'd0;
      end else begin
        // The setup's results, in its cycles.
        if (st_q == sSetup) begin
          axis_y = ss[1];
          ua = arborist_fp64_pkg::fp64_of_fp32(axis_y ? ay_q : ax_q);
          ub = arborist_fp64_pkg::fp64_of_fp32(axis_y ? by_q : bx_q);
          uc = axis_y ? cy_q : cx_q;
          delta = arborist_fp64_pkg::fp64_sub(ub, ua);
          pos = arborist_fp64_pkg::fp64_lt(kZero, delta);
          neg = arborist_fp64_pkg::fp64_lt(delta, kZero);
          cf = arborist_fp64_pkg::fp64_of_i64(uc);
          cf1 = arborist_fp64_pkg::fp64_add(cf, kOne);
          num_t = arborist_fp64_pkg::fp64_sub(pos ? cf1 : ua, pos ? ua : cf);
          num = ss[0] ? num_t : pos ? kOne : kMinusOne;
          den = ss[0] && !pos ? arborist_fp64_pkg::fp64_neg(delta) : delta;
          setup_val = pos || neg ? arborist_fp64_pkg::fp64_div(num, den) : kInf;
          case (ss)
            16'd0: begin
              tdx_q <= setup_val;
              px_q <= pos;
              nx_q <= neg;
              rem_q <= absdiff(lx_q, cx_q) + absdiff(ly_q, cy_q);
            end
            16'd1: tmx_q <= setup_val;
            16'd2: begin
              tdy_q <= setup_val;
              py_q <= pos;
              ny_q <= neg;
            end
            16'd3: tmy_q <= setup_val;
            default: ;
          endcase
        end
        // A cell's test: counted; a row read invalidates the buffer until it is back.
        if (step_test) begin
          if (outside) n_out_q <= n_out_q + 32'd1;
          else n_in_q <= n_in_q + 32'd1;
          if (!outside && hit) n_hit_q <= n_hit_q + 32'd1;
          if (rd_valid) begin
            tagv_q <= 1'b0;
            st_q <= sWait;
          end
        end
        if (rsp_test) begin
          line_q <= rsp_data;
          tag_q <= row;
          tagv_q <= !rsp_err;
        end
        // A stage's event: the next stage.
        if (event_now && st_q == sReq) begin
          if (ok_q) begin
            st_q <= sCheck;
            cnt_q <= SC[15:0];
            ph_q <= pA;
          end else begin
            st_q <= sResp;
            cnt_q <= RS[15:0];
          end
        end
        if (event_now && st_q == sCheck) begin
          wd = arborist_fp64_pkg::fp64_of_i64({32'd0, dimx_q});
          hd = arborist_fp64_pkg::fp64_of_i64({32'd0, dimy_q});
          qx = arborist_fp64_pkg::fp64_of_fp32(ph_q == pA ? ax_q : bx_q);
          qy = arborist_fp64_pkg::fp64_of_fp32(ph_q == pA ? ay_q : by_q);
          in_space = arborist_fp64_pkg::fp64_le(kZero, qx) && arborist_fp64_pkg::fp64_lt(qx, wd) &&
                     arborist_fp64_pkg::fp64_le(kZero, qy) && arborist_fp64_pkg::fp64_lt(qy, hd);
          fx = arborist_fp64_pkg::fp64_floor_i64(qx);
          fy = arborist_fp64_pkg::fp64_floor_i64(qy);
          if (in_space) begin
            st_q <= sStep;
            cnt_q <= ST[15:0];
            tx_q <= fx;
            ty_q <= fy;
            if (ph_q == pA) begin
              cx_q <= fx;
              cy_q <= fy;
            end else begin
              lx_q <= fx;
              ly_q <= fy;
            end
          end else begin
            st_q <= sResp;
            cnt_q <= RS[15:0];
          end
        end
        if (event_now && st_q == sSetup) begin
          st_q <= sStep;
          cnt_q <= ST[15:0];
          tx_q <= cx_q;
          ty_q <= cy_q;
          ph_q <= pFirst;
        end
        if (event_now && st_q == sResp) st_q <= sIdle;
        if (decided) begin
          if (blocked) begin
            err_q <= read_err;
            st_q <= sResp;
            cnt_q <= RS[15:0];
          end else begin
            // The next cell to test, by default a step away.
            st_q <= sStep;
            cnt_q <= ST[15:0];
            case (ph_q)
              pA: begin
                if (edge_q) begin
                  st_q <= sCheck;
                  cnt_q <= SC[15:0];
                  ph_q <= pB;
                end else begin
                  valid_q <= 1'b1;
                  st_q <= sResp;
                  cnt_q <= RS[15:0];
                end
              end
              pB: begin
                st_q <= sSetup;
                cnt_q <= SU[15:0];
              end
              pSide1: begin
                tx_q <= cx_q;
                ty_q <= cy_q + sy;
                ph_q <= pSide2;
              end
              pLast: begin
                valid_q <= 1'b1;
                st_q <= sResp;
                cnt_q <= RS[15:0];
              end
              default: begin  // pFirst, pCell: the loop's next step; pSide2: the corner's diagonal
                t1 = arborist_fp64_pkg::fp64_lt(tmx_q, kInf) ? tmx_q : kInf;  // std::min(inf, t_max[0])
                t = arborist_fp64_pkg::fp64_lt(tmy_q, t1) ? tmy_q : t1;       // std::min(t, t_max[1])
                in_range = arborist_fp64_pkg::fp64_le(t, kOne);
                tie_x = arborist_fp64_pkg::fp64_eq(tmx_q, t) && cx_q != lx_q;
                tie_y = arborist_fp64_pkg::fp64_eq(tmy_q, t) && cy_q != ly_q;
                tmx_add = arborist_fp64_pkg::fp64_add(tmx_q, tdx_q);
                tmy_add = arborist_fp64_pkg::fp64_add(tmy_q, tdy_q);
                if (ph_q == pSide2 || (rem_q != 64'd0 && in_range && tie_x && tie_y && NO_SUPERCOVER != 0)) begin
                  cx_q <= cx_q + sx;
                  cy_q <= cy_q + sy;
                  tmx_q <= tmx_add;
                  tmy_q <= tmy_add;
                  rem_q <= rem_q - 64'd2;
                  tx_q <= cx_q + sx;
                  ty_q <= cy_q + sy;
                  ph_q <= pCell;
                end else if (rem_q != 64'd0 && in_range && tie_x && tie_y) begin
                  tx_q <= cx_q + sx;
                  ty_q <= cy_q;
                  ph_q <= pSide1;
                end else if (rem_q != 64'd0 && in_range && tie_x) begin
                  cx_q <= cx_q + sx;
                  tmx_q <= tmx_add;
                  rem_q <= rem_q - 64'd1;
                  tx_q <= cx_q + sx;
                  ty_q <= cy_q;
                  ph_q <= pCell;
                end else if (rem_q != 64'd0 && in_range && tie_y) begin
                  cy_q <= cy_q + sy;
                  tmy_q <= tmy_add;
                  rem_q <= rem_q - 64'd1;
                  tx_q <= cx_q;
                  ty_q <= cy_q + sy;
                  ph_q <= pCell;
                end else begin  // the loop is over: the end cell
                  tx_q <= lx_q;
                  ty_q <= ly_q;
                  ph_q <= pLast;
                end
              end
            endcase
          end
        end
      end
    end
  end

  assign busy = st_q != sIdle;
  assign done = st_q == sResp && cnt_q == 16'd0;
  assign valid = valid_q;
  assign err = err_q;
  assign test_valid = step_test;
  assign test_x = tx_q;
  assign test_y = ty_q;
  assign n_inside = n_in_q;
  assign n_outside = n_out_q;
  assign n_hits = n_hit_q;

endmodule
