// The Tree Unit's open-set heap (docs/accel/toolbox.md): two binary min-heaps of 8-byte
// entries {g, slot}, the first in the unit's heap SRAM (DEPTH entries from address 0), the
// second, the spill level, in system RAM (cmd_spill_cap entries from cmd_spill_base). The
// entries live in those memories, not here: the heap issues read and write requests
// (mem_req_*, one at a time) and the node-id reads its tie-break needs (id_req_*), and the
// transactor serves them from the platform's memories; here are the sizes, the two tops and
// the sift datapath. Order: the lower g (binary32, arborist_fp32_pkg), on equal g the lower
// node id (two id reads, the first operand's first), never on the same slot.
// Commands (cmd_valid for one cycle while idle; done rises in the cycle the command ends):
//   CLEAR: both levels empty, the spill level's base and capacity taken;
//   PUSH:  into the heap SRAM, or the spill level when it is full (done_full: both full);
//          sift-up, one parent read a level, the entry written once where it stops;
//   POP:   the lower of the two tops (TOP's choice), then the last entry sifts down from the
//          root, both children read in one request a level;
//   TOP:   which level holds the lower top (done_spill): COMPARE_CYCLES cycles when both
//          levels hold entries, then the id reads of a tie;
//   SCAN:  every entry, both levels in array order, in reads of cmd_scan_burst entries (the
//          data goes from the memory to the caller, not through here).
// Each request is issued in the cycle the response before it arrives (mem_rsp_valid,
// id_rsp_valid), so an operation costs what its memory accesses cost. A request that answers
// mem_rsp_err ends the command (done_err), as the TLM model does.
// TIE_FLIP (test only, 0 in the chip) reverses the id tie-break: the co-verification test must
// catch it.
module tree_unit_heap #(
    parameter int DEPTH = 256,
    parameter int COMPARE_CYCLES = 1,  // >= 1
    parameter int TIE_FLIP = 0
) (
    input  logic                       clk,
    input  logic                       rst,
    input  logic                       cmd_valid,
    input  logic [2:0]                 cmd_op,
    input  logic [31:0]                cmd_g,
    input  logic [31:0]                cmd_slot,
    input  logic [63:0]                cmd_spill_base,
    input  logic [31:0]                cmd_spill_cap,
    input  logic [16:0]                cmd_scan_burst,
    output logic                       done,
    output logic                       done_full,
    output logic                       done_err,
    output logic                       done_spill,
    output logic [$clog2(DEPTH+1)-1:0] heap_size,
    output logic [31:0]                spill_size,
    output logic [31:0]                heap_top_g,
    output logic [31:0]                heap_top_slot,
    output logic [31:0]                spill_top_g,
    output logic [31:0]                spill_top_slot,
    output logic                       mem_req_valid,
    output logic                       mem_req_write,
    output logic                       mem_req_spill,
    output logic [63:0]                mem_req_addr,
    output logic [16:0]                mem_req_entries,
    output logic [31:0]                mem_req_g,
    output logic [31:0]                mem_req_slot,
    input  logic                       mem_rsp_valid,
    input  logic                       mem_rsp_err,
    input  logic [31:0]                mem_rsp_g0,
    input  logic [31:0]                mem_rsp_slot0,
    input  logic [31:0]                mem_rsp_g1,
    input  logic [31:0]                mem_rsp_slot1,
    output logic                       id_req_valid,
    output logic [31:0]                id_req_slot,
    input  logic                       id_rsp_valid,
    input  logic [31:0]                id_rsp_id
);
  localparam int SW = $clog2(DEPTH + 1);
  localparam int CW = $clog2(COMPARE_CYCLES + 1) + 1;
  localparam logic [2:0] OP_CLEAR = 3'd0, OP_PUSH = 3'd1, OP_POP = 3'd2, OP_TOP = 3'd3, OP_SCAN = 3'd4;
  localparam logic [3:0] S_IDLE = 4'd0, S_SEL = 4'd1, S_IDA = 4'd2, S_IDB = 4'd3, S_PUSH_RD = 4'd4,
                         S_PUSH_MV = 4'd5, S_POP_LAST = 4'd6, S_POP_KIDS = 4'd7, S_POP_MV = 4'd8, S_FIN = 4'd9,
                         S_SCAN = 4'd10;
  // The compare waiting for its id reads: new entry vs parent, right vs left child, the
  // smaller child vs the sifting entry, spill top vs heap top.
  localparam logic [1:0] CMP_PUSH = 2'd0, CMP_KIDS = 2'd1, CMP_LAST = 2'd2, CMP_SEL = 2'd3;
  localparam logic [SW-1:0] FULL = DEPTH[SW-1:0];

  // {decided, a < b} from the costs alone: decided unless the costs are equal and the slots
  // differ (then the ids decide).
  function automatic logic [1:0] quick(input logic [31:0] ag, input logic [31:0] as, input logic [31:0] bg,
                                       input logic [31:0] bs);
    if (!arborist_fp32_pkg::fp32_eq(ag, bg)) quick = {1'b1, arborist_fp32_pkg::fp32_lt(ag, bg)};
    else quick = {as == bs, 1'b0};
  endfunction

  logic [3:0] st_q, st_d;
  logic [2:0] op_q, op_d;
  logic lvl_q, lvl_d;                         // the level the command works on (1: spill)
  logic [SW-1:0] size0_q, size0_d;
  logic [31:0] size1_q, size1_d, cap1_q, cap1_d;
  logic [63:0] base1_q, base1_d;
  logic [16:0] burst_q, burst_d;
  logic [31:0] top0_g_q, top0_g_d, top0_s_q, top0_s_d, top1_g_q, top1_g_d, top1_s_q, top1_s_d;
  logic [31:0] e_g_q, e_g_d, e_s_q, e_s_d;    // the entry that sifts (push: the new one; pop: the last)
  logic [31:0] c0_g_q, c0_g_d, c0_s_q, c0_s_d, c1_g_q, c1_g_d, c1_s_q, c1_s_d;  // parent / children
  logic [31:0] i_q, i_d;                      // the index the entry is at
  logic n2_q, n2_d, k_q, k_d;                 // both children read; the smaller one
  logic [31:0] ida_q, ida_d;
  logic [1:0] cmp_q, cmp_d;
  logic [CW-1:0] cnt_q, cnt_d;
  logic [31:0] wr_i_q, wr_i_d, wr_g_q, wr_g_d, wr_s_q, wr_s_d;  // the write in flight

  // The request of this cycle: level and entry index (the address follows).
  logic rq_lvl;
  logic [31:0] rq_i;
  // Outcomes within the cycle: a compare resolved (which, a < b), the children compared (the
  // smaller), the sifting entry compared, a pop to start on a level.
  logic res_v, res, kid_go, kid_k, last_go, last_res, pop_go, pop_lvl;
  logic [1:0] res_cmp, q;
  logic [31:0] sz, l, ck_g, ck_s, cnt32;

  always_comb begin
    st_d = st_q;
    op_d = op_q;
    lvl_d = lvl_q;
    size0_d = size0_q;
    size1_d = size1_q;
    cap1_d = cap1_q;
    base1_d = base1_q;
    burst_d = burst_q;
    top0_g_d = top0_g_q;
    top0_s_d = top0_s_q;
    top1_g_d = top1_g_q;
    top1_s_d = top1_s_q;
    e_g_d = e_g_q;
    e_s_d = e_s_q;
    c0_g_d = c0_g_q;
    c0_s_d = c0_s_q;
    c1_g_d = c1_g_q;
    c1_s_d = c1_s_q;
    i_d = i_q;
    n2_d = n2_q;
    k_d = k_q;
    ida_d = ida_q;
    cmp_d = cmp_q;
    cnt_d = cnt_q;
    wr_i_d = wr_i_q;
    wr_g_d = wr_g_q;
    wr_s_d = wr_s_q;
    done = 1'b0;
    done_full = 1'b0;
    done_err = 1'b0;
    done_spill = lvl_q;
    mem_req_valid = 1'b0;
    mem_req_write = 1'b0;
    mem_req_entries = 17'd1;
    mem_req_g = 32'd0;
    mem_req_slot = 32'd0;
    id_req_valid = 1'b0;
    id_req_slot = 32'd0;
    rq_lvl = lvl_q;
    rq_i = 32'd0;
    res_v = 1'b0;
    res = 1'b0;
    res_cmp = CMP_PUSH;
    kid_go = 1'b0;
    kid_k = 1'b0;
    last_go = 1'b0;
    last_res = 1'b0;
    pop_go = 1'b0;
    pop_lvl = 1'b0;
    q = 2'b00;
    ck_g = 32'd0;
    ck_s = 32'd0;
    l = 32'd0;
    cnt32 = 32'd0;
    sz = lvl_q ? size1_q : {{(32 - SW) {1'b0}}, size0_q};

    // 1. The state's own step: a command taken, a response taken.
    case (st_q)
      S_IDLE:
        if (cmd_valid) begin
          op_d = cmd_op;
          case (cmd_op)
            OP_CLEAR: begin
              size0_d = '0;
              size1_d = 32'd0;
              cap1_d = cmd_spill_cap;
              base1_d = cmd_spill_base;
              done = 1'b1;
            end
            OP_PUSH:
              if (size0_q >= FULL && size1_q >= cap1_q) begin
                done = 1'b1;
                done_full = 1'b1;
              end else begin
                lvl_d = size0_q >= FULL;
                done_spill = lvl_d;
                rq_lvl = lvl_d;
                i_d = lvl_d ? size1_q : {{(32 - SW) {1'b0}}, size0_q};
                if (lvl_d) size1_d = size1_q + 32'd1;
                else size0_d = size0_q + 1'b1;
                e_g_d = cmd_g;
                e_s_d = cmd_slot;
                mem_req_valid = 1'b1;
                if (i_d == 32'd0) begin  // the first entry: written at the root
                  mem_req_write = 1'b1;
                  mem_req_g = cmd_g;
                  mem_req_slot = cmd_slot;
                  st_d = S_FIN;
                end else begin  // its parent
                  rq_i = (i_d - 32'd1) >> 1;
                  st_d = S_PUSH_RD;
                end
              end
            OP_POP, OP_TOP:
              if (size0_q == '0 || size1_q == 32'd0) begin  // one level at most: no compare
                if (cmd_op == OP_POP) begin
                  pop_go = 1'b1;
                  pop_lvl = size1_q != 32'd0;
                end else begin
                  done = 1'b1;
                  done_spill = size1_q != 32'd0;
                end
              end else begin
                cnt_d = COMPARE_CYCLES[CW-1:0] - 1'b1;
                st_d = S_SEL;
              end
            OP_SCAN: begin
              burst_d = cmd_scan_burst;
              i_d = 32'd0;
              if (size0_q != '0 || size1_q != 32'd0) begin
                lvl_d = size0_q == '0;
                rq_lvl = lvl_d;
                sz = lvl_d ? size1_q : {{(32 - SW) {1'b0}}, size0_q};
                mem_req_valid = 1'b1;
                mem_req_entries = sz < {15'd0, cmd_scan_burst} ? sz[16:0] : cmd_scan_burst;
                st_d = S_SCAN;
              end else begin
                done = 1'b1;
              end
            end
            default: done = 1'b1;
          endcase
        end
      S_SEL:
        if (cnt_q != '0) begin
          cnt_d = cnt_q - 1'b1;
        end else begin  // the spill top against the heap top
          q = quick(top1_g_q, top1_s_q, top0_g_q, top0_s_q);
          if (q[1]) begin
            res_v = 1'b1;
            res_cmp = CMP_SEL;
            res = q[0];
          end else begin
            id_req_valid = 1'b1;
            id_req_slot = top1_s_q;
            cmp_d = CMP_SEL;
            st_d = S_IDA;
          end
        end
      S_IDA:
        if (id_rsp_valid) begin  // the first operand's id; now the second's
          ida_d = id_rsp_id;
          id_req_valid = 1'b1;
          case (cmp_q)
            CMP_PUSH: id_req_slot = c0_s_q;
            CMP_KIDS: id_req_slot = c0_s_q;
            CMP_LAST: id_req_slot = e_s_q;
            default: id_req_slot = top0_s_q;
          endcase
          st_d = S_IDB;
        end
      S_IDB:
        if (id_rsp_valid) begin
          res_v = 1'b1;
          res_cmp = cmp_q;
          res = TIE_FLIP != 0 ? ida_q > id_rsp_id : ida_q < id_rsp_id;
        end
      S_PUSH_RD:
        if (mem_rsp_valid) begin
          if (mem_rsp_err) begin
            done = 1'b1;
            done_err = 1'b1;
            st_d = S_IDLE;
          end else begin  // the parent: does the new entry go above it?
            c0_g_d = mem_rsp_g0;
            c0_s_d = mem_rsp_slot0;
            q = quick(e_g_q, e_s_q, mem_rsp_g0, mem_rsp_slot0);
            if (q[1]) begin
              res_v = 1'b1;
              res_cmp = CMP_PUSH;
              res = q[0];
            end else begin
              id_req_valid = 1'b1;
              id_req_slot = e_s_q;
              cmp_d = CMP_PUSH;
              st_d = S_IDA;
            end
          end
        end
      S_POP_LAST:
        if (mem_rsp_valid) begin
          if (mem_rsp_err) begin
            done = 1'b1;
            done_err = 1'b1;
            st_d = S_IDLE;
          end else begin  // the last entry, to sift down from the root
            e_g_d = mem_rsp_g0;
            e_s_d = mem_rsp_slot0;
            i_d = 32'd0;
            mem_req_valid = 1'b1;
            if (sz <= 32'd1) begin
              mem_req_write = 1'b1;
              mem_req_g = mem_rsp_g0;
              mem_req_slot = mem_rsp_slot0;
              st_d = S_FIN;
            end else begin
              rq_i = 32'd1;
              n2_d = sz > 32'd2;
              mem_req_entries = n2_d ? 17'd2 : 17'd1;
              st_d = S_POP_KIDS;
            end
          end
        end
      S_POP_KIDS:
        if (mem_rsp_valid) begin
          if (mem_rsp_err) begin
            done = 1'b1;
            done_err = 1'b1;
            st_d = S_IDLE;
          end else begin
            c0_g_d = mem_rsp_g0;
            c0_s_d = mem_rsp_slot0;
            c1_g_d = mem_rsp_g1;
            c1_s_d = mem_rsp_slot1;
            if (n2_q) begin  // the right child against the left
              q = quick(mem_rsp_g1, mem_rsp_slot1, mem_rsp_g0, mem_rsp_slot0);
              if (q[1]) begin
                res_v = 1'b1;
                res_cmp = CMP_KIDS;
                res = q[0];
              end else begin
                id_req_valid = 1'b1;
                id_req_slot = mem_rsp_slot1;
                cmp_d = CMP_KIDS;
                st_d = S_IDA;
              end
            end else begin
              kid_go = 1'b1;
            end
          end
        end
      S_PUSH_MV, S_POP_MV, S_FIN:
        if (mem_rsp_valid) begin
          if (!mem_rsp_err && wr_i_q == 32'd0) begin  // the root written: the level's top
            if (lvl_q) begin
              top1_g_d = wr_g_q;
              top1_s_d = wr_s_q;
            end else begin
              top0_g_d = wr_g_q;
              top0_s_d = wr_s_q;
            end
          end
          if (mem_rsp_err || st_q == S_FIN) begin
            done = 1'b1;
            done_err = mem_rsp_err;
            st_d = S_IDLE;
          end else if (st_q == S_PUSH_MV) begin  // one level up: its parent, or the root
            mem_req_valid = 1'b1;
            if (i_q != 32'd0) begin
              rq_i = (i_q - 32'd1) >> 1;
              st_d = S_PUSH_RD;
            end else begin
              mem_req_write = 1'b1;
              mem_req_g = e_g_q;
              mem_req_slot = e_s_q;
              st_d = S_FIN;
            end
          end else begin  // one level down: its children, or the entry stops here
            l = {i_q[30:0], 1'b1};
            mem_req_valid = 1'b1;
            if (l >= sz) begin
              rq_i = i_q;
              mem_req_write = 1'b1;
              mem_req_g = e_g_q;
              mem_req_slot = e_s_q;
              st_d = S_FIN;
            end else begin
              rq_i = l;
              n2_d = l + 32'd1 < sz;
              mem_req_entries = n2_d ? 17'd2 : 17'd1;
              st_d = S_POP_KIDS;
            end
          end
        end
      S_SCAN:
        if (mem_rsp_valid) begin
          cnt32 = i_q + {15'd0, burst_q};
          if (mem_rsp_err) begin
            done = 1'b1;
            done_err = 1'b1;
            st_d = S_IDLE;
          end else if (cnt32 < sz) begin  // the level's next burst
            i_d = cnt32;
            rq_i = cnt32;
            mem_req_valid = 1'b1;
            mem_req_entries = sz - cnt32 < {15'd0, burst_q} ? sz[16:0] - cnt32[16:0] : burst_q;
          end else if (!lvl_q && size1_q != 32'd0) begin  // the spill level's first
            lvl_d = 1'b1;
            rq_lvl = 1'b1;
            i_d = 32'd0;
            mem_req_valid = 1'b1;
            mem_req_entries = size1_q < {15'd0, burst_q} ? size1_q[16:0] : burst_q;
          end else begin
            done = 1'b1;
            st_d = S_IDLE;
          end
        end
      default: st_d = S_IDLE;
    endcase

    // 2. A compare resolved in this cycle.
    if (res_v) begin
      case (res_cmp)
        CMP_PUSH: begin
          mem_req_valid = 1'b1;
          mem_req_write = 1'b1;
          rq_i = i_q;
          if (res) begin  // the parent moves down to the entry's place; the entry goes up
            mem_req_g = c0_g_d;
            mem_req_slot = c0_s_d;
            i_d = (i_q - 32'd1) >> 1;
            st_d = S_PUSH_MV;
          end else begin  // the entry stops here
            mem_req_g = e_g_q;
            mem_req_slot = e_s_q;
            st_d = S_FIN;
          end
        end
        CMP_KIDS: begin
          kid_go = 1'b1;
          kid_k = res;
        end
        CMP_LAST: begin
          last_go = 1'b1;
          last_res = res;
        end
        default: begin  // CMP_SEL: the level with the lower top
          if (op_q == OP_POP) begin
            pop_go = 1'b1;
            pop_lvl = res;
          end else begin
            done = 1'b1;
            done_spill = res;
            st_d = S_IDLE;
          end
        end
      endcase
    end

    // 3. The smaller child against the sifting entry.
    if (kid_go) begin
      k_d = kid_k;
      ck_g = kid_k ? c1_g_d : c0_g_d;
      ck_s = kid_k ? c1_s_d : c0_s_d;
      q = quick(ck_g, ck_s, e_g_q, e_s_q);
      if (q[1]) begin
        last_go = 1'b1;
        last_res = q[0];
      end else begin
        id_req_valid = 1'b1;
        id_req_slot = ck_s;
        cmp_d = CMP_LAST;
        st_d = S_IDA;
      end
    end

    // 4. The sift-down step: the child moves up, or the entry stops here.
    if (last_go) begin
      mem_req_valid = 1'b1;
      mem_req_write = 1'b1;
      rq_i = i_q;
      if (last_res) begin
        mem_req_g = k_d ? c1_g_d : c0_g_d;
        mem_req_slot = k_d ? c1_s_d : c0_s_d;
        i_d = {i_q[30:0], 1'b1} + {31'd0, k_d};
        st_d = S_POP_MV;
      end else begin
        mem_req_g = e_g_q;
        mem_req_slot = e_s_q;
        st_d = S_FIN;
      end
    end

    // 5. A pop on a level: nothing to do when it is empty or holds one entry; else its last
    // entry is read.
    if (pop_go) begin
      lvl_d = pop_lvl;
      done_spill = pop_lvl;
      rq_lvl = pop_lvl;
      sz = pop_lvl ? size1_q : {{(32 - SW) {1'b0}}, size0_q};
      if (sz != 32'd0) begin
        if (pop_lvl) size1_d = size1_q - 32'd1;
        else size0_d = size0_q - 1'b1;
      end
      if (sz <= 32'd1) begin
        done = 1'b1;
        st_d = S_IDLE;
      end else begin
        rq_i = sz - 32'd1;
        mem_req_valid = 1'b1;
        st_d = S_POP_LAST;
      end
    end

    if (mem_req_valid && mem_req_write) begin
      wr_i_d = rq_i;
      wr_g_d = mem_req_g;
      wr_s_d = mem_req_slot;
    end
  end

  assign mem_req_spill = rq_lvl;
  assign mem_req_addr = rq_lvl ? base1_q + {29'd0, rq_i, 3'd0} : {29'd0, rq_i, 3'd0};

  always_ff @(posedge clk) begin
    if (rst) begin
      st_q <= S_IDLE;
      op_q <= OP_CLEAR;
      lvl_q <= 1'b0;
      size0_q <= '0;
      size1_q <= 32'd0;
      cap1_q <= 32'd0;
      base1_q <= 64'd0;
      burst_q <= 17'd1;
      top0_g_q <= 32'd0;
      top0_s_q <= 32'hFFFF_FFFF;
      top1_g_q <= 32'd0;
      top1_s_q <= 32'hFFFF_FFFF;
      cnt_q <= '0;
    end else begin
      st_q <= st_d;
      op_q <= op_d;
      lvl_q <= lvl_d;
      size0_q <= size0_d;
      size1_q <= size1_d;
      cap1_q <= cap1_d;
      base1_q <= base1_d;
      burst_q <= burst_d;
      top0_g_q <= top0_g_d;
      top0_s_q <= top0_s_d;
      top1_g_q <= top1_g_d;
      top1_s_q <= top1_s_d;
      cnt_q <= cnt_d;
    end
    e_g_q <= e_g_d;
    e_s_q <= e_s_d;
    c0_g_q <= c0_g_d;
    c0_s_q <= c0_s_d;
    c1_g_q <= c1_g_d;
    c1_s_q <= c1_s_d;
    i_q <= i_d;
    n2_q <= n2_d;
    k_q <= k_d;
    ida_q <= ida_d;
    cmp_q <= cmp_d;
    wr_i_q <= wr_i_d;
    wr_g_q <= wr_g_d;
    wr_s_q <= wr_s_d;
  end

  assign heap_size = size0_q;
  assign spill_size = size1_q;
  assign heap_top_g = top0_g_q;
  assign heap_top_slot = top0_s_q;
  assign spill_top_g = top1_g_q;
  assign spill_top_slot = top1_s_q;

endmodule
