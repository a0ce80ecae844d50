# The whole chip against the golden FMT* (float32): same samples, radius and map; the path
# (node sequence) and the cost must be equal bit for bit. Each run is its own process.
# Label chip (the default suite); chip-long: the 7-DoF arm at the paper's N (about 90 s of
# VP time per preset), run with ./scripts/test -L chip-long.
set_property(DIRECTORY PROPERTY LABELS vp)
set(CVG ${CMAKE_CURRENT_SOURCE_DIR}/chip_vs_golden.sh)
set(GOLD $<TARGET_FILE:arborist>)
set(VPX $<TARGET_FILE:arborist-vp>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
# Results are read through the schema: arborist-json get FILE FIELD (docs/results.md).
set(AJ $<TARGET_FILE:arborist-json>)

# chip_test(NAME LABEL WORKLOAD SEED N [options...] [CHECKS chip_vs_golden checks...])
function(chip_test name label)
  cmake_parse_arguments(CT "" "" "CHECKS" ${ARGN})
  add_test(NAME chip.${name} COMMAND ${CVG} ${CT_CHECKS} ${GOLD} ${VPX} ${OUT} ${CT_UNPARSED_ARGUMENTS})
  set_tests_properties(chip.${name} PROPERTIES LABELS "${label}" TIMEOUT 900 ENVIRONMENT "ARBORIST_JSON=${AJ}")
endfunction()

# The five workloads (embedded generators) at the paper's N, both presets; the 7-DoF arm at
# N = 3000 in the default suite and at the paper's N in chip-long.
foreach(preset asic-tigris+pqr asic-tigris)
  string(REPLACE "asic-" "" p ${preset})
  chip_test(2d-city.${p} chip 2d-city 1 20000 -- --preset ${preset} CHECKS --expect-path)
  chip_test(2d-maze.${p} chip 2d-maze 1 20000 -- --preset ${preset} CHECKS --expect-path)
  chip_test(3d-drone.${p} chip 3d-drone 1 20000 -- --preset ${preset} CHECKS --expect-path)
  chip_test(5d-arm.${p} chip 5d-arm 1 10000 -- --preset ${preset} CHECKS --expect-path)
  chip_test(7d-arm.${p} chip 7d-arm 1 3000 -- --preset ${preset} CHECKS --expect-path)
  chip_test(7d-arm-paper-n.${p} chip-long 7d-arm 1 10000 -- --preset ${preset} CHECKS --expect-path)
endforeach()
# Bounded list and valid-query storage at one entry (docs/accel/pqr.md): the baseline's list
# FIFO, and PQR's ring cut to 64 entries so the arm's lists are scanned in chunks.
chip_test(2d-maze.tigris-one-entry-storage chip 2d-maze 1 3000 -- --preset asic-tigris
          --set accel.pqr.list_fifo.entries=1 --set accel.pqr.valid_fifo.entries=1 CHECKS --expect-path --cycles-differ)
chip_test(5d-arm.pqr-small-ring chip 5d-arm 1 1500 -- --preset asic-tigris+pqr --set accel.pqr.ncache.size=512
          --set accel.pqr.valid_fifo.entries=2 CHECKS --expect-path --counter-positive accel.control.list_chunks)
chip_test(arborist.one-entry-storage chip 2d-city 1 3000 -- --preset asic-tigris+pqr+toolbox
          --set accel.pqr.valid_fifo.entries=1 CHECKS --planner arborist --expect-path --cycles-differ)
# 20 random seeds, smaller N, spread over the workloads; each finds a path (the 2D maps need
# more samples than the others for that).
set(_wls 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
foreach(seed RANGE 2 21)
  math(EXPR k "${seed} % 5")
  list(GET _wls ${k} wl)
  set(n 2000)
  if(k LESS 2)
    set(n 6000)
  endif()
  chip_test(seed${seed}.${wl} chip ${wl} ${seed} ${n} CHECKS --expect-path)
endforeach()
# The problem flags both front ends share (problem_flags.hpp) mean the same on the chip: another
# generated map, the user's start (rounded to float32) and goal, and a --radius that is the
# chip's RADIUS (r_n is 18.88 here), for FMT* and for Arborist.
set(_shared --map-seed 2 --start 40.3,15.7 --goal 400.5,300.5 --radius 25)
chip_test(shared_flags.fmt chip 2d-maze 3 4000 ${_shared} CHECKS --expect-path)
chip_test(shared_flags.arborist chip 2d-maze 3 4000 ${_shared} -- --preset asic-tigris+pqr+toolbox
          CHECKS --planner arborist --expect-path)
# Arborist on the chip (asic-tigris+pqr+toolbox) against the golden Arborist: the path, the
# cost and the algorithmic counters (rounds, splits, overrides, hibernations, reactivations,
# pruned trees, peak active trees). Every workload at 10 seeds (planner_seeds).
# planner_seeds(PLANNER): the planner on every workload at 10 seeds on the toolbox preset, two
# per workload at a small N in the default suite, the rest at a larger N under chip-long. The
# golden finds a path in each (2d-maze seed 10 at N 6000 has none, so seed 11 stands in).
function(planner_seeds planner)
  foreach(seed RANGE 1 10)
    foreach(case "2d-city;6000;3000" "2d-maze;6000;3000" "3d-drone;4000;2000" "5d-arm;3000;1500" "7d-arm;2000;1000")
      list(GET case 0 wl)
      list(GET case 1 n_long)
      list(GET case 2 n_short)
      set(s ${seed})
      if(wl STREQUAL "2d-maze" AND seed EQUAL 10)
        set(s 11)
      endif()
      set(label chip-long)
      set(n ${n_long})
      if(seed LESS 3)
        set(label chip)
        set(n ${n_short})
      endif()
      chip_test(${planner}.${wl}.seed${s} ${label} ${wl} ${s} ${n} -- --preset asic-tigris+pqr+toolbox
                CHECKS --planner ${planner} --expect-path)
    endforeach()
  endforeach()
endfunction()
set(ARB --planner arborist --expect-path)
planner_seeds(arborist)
# Arborist's options on both sides: the histogram Split Detector, parents from every tree, the
# ablations, a tree count below the workload's.
chip_test(arborist.histogram chip 2d-city 3 4000 --split histogram --histogram-bins 128 CHECKS ${ARB})
chip_test(arborist.histogram_arm chip 5d-arm 2 1500 --split histogram --histogram-bins 64 --beta 0.3 CHECKS ${ARB})
chip_test(arborist.parents_all chip 2d-maze 7 4000 --parents all CHECKS ${ARB})
chip_test(arborist.no_termination_check chip 2d-city 4 3000 --no-termination-check CHECKS ${ARB})
chip_test(arborist.no_heuristic chip 3d-drone 3 2000 --no-heuristic CHECKS ${ARB})
chip_test(arborist.three_trees chip 2d-maze 7 4000 --max-trees 3 --beta 0.25 CHECKS ${ARB})
# Microarchitecture knobs change Arborist's cycles, never its results.
set(AMOVES CHECKS ${ARB} --cycles-differ)
# Tree Units beyond the tree count stay idle: results and cycles alike are those of fewer units
# (16 against the default 8, for 4 trees).
chip_test(arborist.sweep.more_units chip 2d-maze 7 4000 --max-trees 4 -- --set accel.tree.units=16 CHECKS ${ARB} --cycles-same)
chip_test(arborist.sweep.serial_toolbox chip 2d-city 6 3000 --split histogram -- --set accel.split.axis_pipelines=1
          --set accel.split.points_per_cycle=1 --set accel.split.lzr_bits_per_cycle=8 --set accel.arbiter.claims_per_cycle=1
          --set accel.arbiter.compare_cycles=4 --set accel.manager.table_cycles=3 --set accel.manager.round_cycles=5
          --set accel.tree.scan_burst=1 ${AMOVES})
chip_test(arborist.sweep.substrate chip 3d-drone 5 2000 -- --set accel.kd.search.top_tree_units=4
          --set accel.kd.search.bucket_units=4
          --set accel.point_mem.banks=8 --set accel.min_connect.units=2 --set accel.collision.units=2 --set accel.pqr.ncache.size=4K ${AMOVES})
chip_test(arborist.capacity.heap_spills chip 2d-city 7 3000 -- --set accel.heap_mem.size=64 ${AMOVES}
          --counter-positive accel.tree.spill_pushes)
# The KD-tree's caches, the Balance FIFO (a shallow lane, and none), each memory's latency and
# the state memory's banks, one knob a test so that one the model ignores fails.
chip_test(arborist.sweep.kd_top_cache chip 2d-maze 8 3000 -- --set accel.kd.search.top_cache.size=512
          --set accel.kd.search.top_cache.ways=1 ${AMOVES})
chip_test(arborist.sweep.kd_bucket_cache chip 2d-maze 8 3000 -- --set accel.kd.search.bucket_cache.size=512 ${AMOVES})
chip_test(arborist.sweep.bfifo_threshold chip 2d-city 6 3000 -- --set accel.pqr.bfifo.threshold=1 ${AMOVES})
chip_test(arborist.sweep.bfifo_off chip 2d-city 6 3000 -- --set accel.pqr.bfifo.enabled=false ${AMOVES})
chip_test(arborist.sweep.state_latency chip 3d-drone 4 2000 -- --set accel.state_mem.read_latency=3
          --set accel.state_mem.write_latency=2 ${AMOVES})
chip_test(arborist.sweep.point_latency chip 3d-drone 4 2000 -- --set accel.point_mem.read_latency=3 ${AMOVES})
chip_test(arborist.sweep.heap_latency chip 2d-maze 8 3000 -- --set accel.heap_mem.read_latency=3
          --set accel.heap_mem.write_latency=2 ${AMOVES})
chip_test(arborist.sweep.state_banks chip 2d-city 6 3000 -- --set accel.state_mem.banks=2 ${AMOVES})
chip_test(arborist.sweep.quantum_and_dmi chip 2d-maze 8 3000 -- --set core.quantum_ns=10 --set core.dmi=false CHECKS ${ARB})

# The Hierarchical Query Distributor with Query Filter (accel.kd.hqd, HQD_CTRL): the toolbox
# preset with it on plans the golden's path and cost, with discard (duplicates discarded), with
# discard off, and with 64 sets of one TTU; on the defaults it moves cycles. Bad HQD_CTRL.SETS
# values end the query with BAD_CONFIG naming HQD_CTRL (0x0a8); bad flags are refused.
set(HQD -- --preset asic-tigris+pqr+toolbox --set accel.kd.hqd.enabled=true)
chip_test(arborist.hqd chip 2d-city 1 2000 ${HQD} CHECKS ${ARB} --counter-positive accel.kd.hqd.discarded)
chip_test(arborist.hqd_discard_off chip 2d-city 1 2000 ${HQD} --discard off CHECKS ${ARB})
chip_test(arborist.hqd_64_sets chip 2d-maze 8 3000 ${HQD} --hqd-sets 64 --set accel.kd.hqd.fifo_entries=1
          CHECKS ${ARB} --counter-positive accel.kd.hqd.set63.issued)
chip_test(arborist.sweep.hqd chip 2d-city 6 3000 -- --set accel.kd.hqd.enabled=true ${AMOVES})
chip_test(hqd.fmt chip 3d-drone 2 2000 -- --set accel.kd.hqd.enabled=true --hqd-sets 4 CHECKS --expect-path)
add_test(NAME chip.hqd.sets_not_a_divisor COMMAND ${EXPECT} 1 "query failed: BAD_CONFIG: HQD_CTRL.SETS 3 is not a divisor"
         ${VPX} run --workload 2d-city --samples 500 --set accel.kd.hqd.enabled=true --hqd-sets 3)
add_test(NAME chip.hqd.sets_without_hqd COMMAND ${EXPECT} 1 "query failed: BAD_CONFIG: HQD_CTRL.SETS 8 with no query distributor"
         ${VPX} run --workload 2d-city --samples 500 --hqd-sets 8)
add_test(NAME chip.hqd.bad_discard COMMAND ${EXPECT} 2 "--discard maybe: expected on or off"
         ${VPX} run --workload 2d-city --samples 500 --discard maybe)
add_test(NAME chip.hqd.bad_sets_parameter COMMAND ${EXPECT} 2 "accel.kd.hqd.sets: 3 does not divide the 64"
         ${VPX} run --workload 2d-city --samples 500 --set accel.kd.hqd.enabled=true --set accel.kd.hqd.sets=3)
set_tests_properties(chip.hqd.sets_not_a_divisor chip.hqd.sets_without_hqd chip.hqd.bad_discard
                     chip.hqd.bad_sets_parameter PROPERTIES LABELS "chip" TIMEOUT 300)

# BFMT* on the chip (two Tree Units, a state table per tree) against the golden BFMT*: the path,
# the cost, the expansions and collision checks of both trees. Every workload at 10 seeds
# (planner_seeds).
set(BF --planner bfmt --expect-path)
planner_seeds(bfmt)
# Microarchitecture knobs change BFMT*'s cycles, never its results: the Tigris baseline with two
# Tree Units (no neighbour cache: the min-connect units recompute costs from each tree's table),
# a narrower substrate with slower state memory, and heap spills from both trees' halves of the
# spill region.
set(BMOVES CHECKS ${BF} --cycles-differ)
chip_test(bfmt.sweep.tigris_two_units chip 2d-maze 5 4000 -- --preset asic-tigris --set accel.tree.units=2 ${BMOVES})
chip_test(bfmt.sweep.substrate chip 3d-drone 4 2000 -- --set accel.kd.search.top_tree_units=4
          --set accel.kd.search.bucket_units=4 --set accel.min_connect.units=2
          --set accel.collision.units=2 --set accel.state_mem.read_latency=4 --set accel.pqr.ncache.size=4K ${BMOVES})
chip_test(bfmt.capacity.heap_spills chip 2d-city 6 4000 -- --set accel.heap_mem.size=64 ${BMOVES}
          --counter-positive accel.tree.unit1.spill_pushes)
chip_test(bfmt.sweep.quantum_and_dmi chip 7d-arm 5 1000 -- --set core.quantum_ns=10 --set core.dmi=false CHECKS ${BF})
# No path: the backward tree exhausts before the trees meet, on both sides alike.
chip_test(bfmt.no_path chip 2d-maze 4 3000 CHECKS --planner bfmt)

# IAFMT* and IABFMT* on the chip (the batch sampler, the on-chip rebuild, the iteration loop)
# against the golden planners: the path, the cost, the expansions and collision checks summed
# over the iterations, the iterations run and the iteration the path comes from. Every
# workload at 10 seeds: two per workload at a small N and 2 iterations in the default suite,
# the rest at a larger N and the default 4 iterations under chip-long. IABFMT*'s two state
# tables of the later batches need more than the default 512 KiB state memory at the long N.
function(informed_seeds planner)
  foreach(seed RANGE 1 10)
    foreach(case "2d-city;6000;3000" "2d-maze;4000;3000" "3d-drone;2000;1000" "5d-arm;1000;500" "7d-arm;600;300")
      list(GET case 0 wl)
      list(GET case 1 n_long)
      list(GET case 2 n_short)
      set(label chip-long)
      set(n ${n_long})
      set(it 4)
      set(extra "")
      if(planner STREQUAL "iabfmt")
        set(extra --set accel.state_mem.size=1M)
      endif()
      if(seed LESS 3)
        set(label chip)
        set(n ${n_short})
        set(it 2)
      endif()
      chip_test(${planner}.${wl}.seed${seed} ${label} ${wl} ${seed} ${n} --iterations ${it} -- ${extra}
                CHECKS --planner ${planner} --expect-path)
    endforeach()
  endforeach()
endfunction()
informed_seeds(iafmt)
informed_seeds(iabfmt)
# Microarchitecture knobs change the iterative variants' cycles, never their results: the batch
# sampler's and the radius unit's latencies with a narrower substrate, and the Tigris baseline.
set(IMOVES CHECKS --planner iafmt --expect-path --cycles-differ)
chip_test(iafmt.sweep.sampler_and_substrate chip 3d-drone 3 1000 --iterations 3 -- --set accel.sampler.burst_bytes=16
          --set accel.sampler.issue_interval=3 --set accel.sampler.test_cycles=11 --set accel.sampler.coord_cycles=4
          --set accel.sampler.rank_cycles=7 --set accel.control.radius_cycles=300 --set accel.kd.search.top_tree_units=4
          --set accel.kd.search.bucket_units=4 --set accel.collision.units=2 --set accel.collision.state_check_cycles=5
          --set accel.pqr.ncache.size=4K ${IMOVES})
chip_test(iafmt.sweep.tigris chip 2d-maze 2 3000 --iterations 2 -- --preset asic-tigris ${IMOVES})
chip_test(iabfmt.sweep.point_memory_spills chip 2d-city 1 3000 --iterations 2 -- --set accel.point_mem.size=16K
          --set accel.kd.constructor.issue_interval=2 CHECKS --planner iabfmt --expect-path --cycles-differ
          --counter-positive accel.point_mem.spilled_accesses)
# The host build (--kd-build host, PLANNER_OPTS.KD_HOST_BUILD): the plan firmware builds every
# KD-tree on the RV32 core, the chip searches it. The plan is the golden's bit for bit (the
# builder writes the constructor's bytes); only cycles move (the same query on the constructor).
set(KDH -- --kd-build host)
chip_test(kd_host.fmt.2d-city chip 2d-city 1 3000 ${KDH} CHECKS --expect-path --cycles-differ)
chip_test(kd_host.fmt.5d-arm chip 5d-arm 2 1500 ${KDH} CHECKS --expect-path --cycles-differ)
chip_test(kd_host.bfmt.2d-maze chip 2d-maze 1 3000 ${KDH} CHECKS --planner bfmt --expect-path --cycles-differ)
chip_test(kd_host.bfmt.3d-drone chip 3d-drone 3 2000 ${KDH} CHECKS --planner bfmt --expect-path --cycles-differ)
chip_test(kd_host.iafmt.2d-city chip 2d-city 1 1500 --iterations 2 ${KDH} CHECKS --planner iafmt --expect-path --cycles-differ)
chip_test(kd_host.iafmt.7d-arm chip 7d-arm 2 300 --iterations 2 ${KDH} CHECKS --planner iafmt --expect-path --cycles-differ)
chip_test(kd_host.iabfmt.3d-drone chip 3d-drone 2 1000 --iterations 2 ${KDH} CHECKS --planner iabfmt --expect-path
          --cycles-differ)
chip_test(kd_host.iabfmt.2d-maze chip 2d-maze 1 3000 --iterations 2 ${KDH} --set accel.state_mem.size=1M
          CHECKS --planner iabfmt --expect-path --cycles-differ)
# The tree's points come back through Point Memory's front: the records beyond it to the spill.
chip_test(kd_host.fmt.point_memory_spills chip 2d-city 2 3000 ${KDH} --set accel.point_mem.size=16K
          CHECKS --expect-path --cycles-differ --counter-positive accel.point_mem.spilled_accesses)
# The handshake from the plan firmware: ABORT while the chip waits for the core (it sees
# STATUS.STATE HOST_BUILD, 7), a firmware that never answers (polling, or asleep in WFI with the
# request's interrupt masked: either run is bounded by --max-time), and a bad --kd-build.
add_test(NAME chip.kd_host.abort_while_waiting COMMAND ${EXPECT} 1 "host build requested in state 7: ABORT"
         ${VPX} run --workload 2d-city --samples 500 --kd-build host --plan-flags 32)
add_test(NAME chip.kd_host.abort_error_code COMMAND ${EXPECT} 1 "plan: error ABORTED"
         ${VPX} run --workload 2d-city --samples 500 --planner iafmt --kd-build host --plan-flags 32)
add_test(NAME chip.kd_host.never_answered_polling COMMAND ${EXPECT} 5 "stopped at .*max-time"
         ${VPX} run --workload 2d-city --samples 500 --kd-build host --plan-flags 65 --max-time 3ms)
add_test(NAME chip.kd_host.never_answered_wfi COMMAND ${EXPECT} 5 "stopped at .*max-time"
         ${VPX} run --workload 2d-city --samples 500 --kd-build host --plan-flags 64 --max-time 3ms)
add_test(NAME chip.kd_host.bad_flag COMMAND ${EXPECT} 2 "--kd-build cpu: expected chip"
         ${VPX} run --workload 2d-city --samples 500 --kd-build cpu)
# The result says who built the KD-tree (kd_build, docs/results.md).
add_test(NAME chip.kd_host.result_field COMMAND sh -c "mkdir -p ${OUT} && \
         ${VPX} run --workload 2d-city --samples 500 --kd-build host --quiet --json ${OUT}/kdh.json && \
         ${VPX} run --workload 2d-city --samples 500 --quiet --json ${OUT}/kdc.json && \
         test \"$(${AJ} get ${OUT}/kdh.json kd_build)\" = host && test \"$(${AJ} get ${OUT}/kdc.json kd_build)\" = chip")
set_tests_properties(chip.kd_host.abort_while_waiting chip.kd_host.abort_error_code chip.kd_host.never_answered_polling
                     chip.kd_host.never_answered_wfi chip.kd_host.bad_flag chip.kd_host.result_field
                     PROPERTIES LABELS "chip" TIMEOUT 300)
# A later batch that does not fit: IABFMT*'s two state tables at iteration 2 (CAPACITY_STATE_TABLE
# naming BATCH_SAMPLES; the first batches ran).
add_test(NAME chip.error.iabfmt_batch_state_tables COMMAND ${EXPECT} 1
         "CAPACITY_STATE_TABLE: .* kept samples, BATCH_SAMPLES 3000, the start and the goal: .* nodes in 2 state table"
         ${VPX} run --workload 2d-city --samples 3000 --planner iabfmt --set accel.state_mem.size=256K)
add_test(NAME chip.error.iafmt_zero_iterations
         COMMAND ${EXPECT} 1 "BAD_CONFIG: ITERATIONS is 0 for the iterative variant IAFMT"
         ${VPX} run --workload 2d-city --samples 500 --planner iafmt --iterations 0)
set_tests_properties(chip.error.iabfmt_batch_state_tables chip.error.iafmt_zero_iterations
                     PROPERTIES LABELS "chip" TIMEOUT 300)

# Timing knobs change cycles, never results (and the capacities spill with their cost): each
# case also runs with the defaults and must move cycles, so a knob that is ignored fails.
set(SW 2d-maze 7 4000)
set(MOVES CHECKS --expect-path --cycles-differ)
chip_test(sweep.one_ttu_one_bu chip ${SW} -- --set accel.kd.search.top_tree_units=1 --set accel.kd.search.bucket_units=1
          ${MOVES} --counter-positive accel.kd.search.bucket_units.stall_cycles)
chip_test(sweep.small_caches chip ${SW} -- --set accel.kd.search.top_cache.size=256
          --set accel.kd.search.bucket_cache.size=256 --set accel.kd.search.top_cache.ways=1 ${MOVES})
chip_test(sweep.point_banks_4 chip ${SW} -- --set accel.point_mem.banks=4 --set accel.pqr.bfifo.enabled=false ${MOVES})
chip_test(sweep.serial_units chip ${SW} -- --set accel.pqr.qid.width=1 --set accel.min_connect.units=1 --set accel.collision.units=1 ${MOVES})
chip_test(sweep.slow_memories chip ${SW} -- --set accel.state_mem.read_latency=4 --set accel.point_mem.read_latency=3 --set accel.dma.burst_bytes=8 ${MOVES})
chip_test(sweep.tiny_neighbour_cache chip ${SW} -- --set accel.pqr.ncache.size=256 --set accel.pqr.ncache.tags=2
          ${MOVES} --counter-positive accel.pqr.ncache.tag_evictions)
chip_test(sweep.datapath_2_dims chip 5d-arm 3 1500 -- --set accel.kd.search.dims_per_cycle=2
          --set accel.kd.bucket_size=8 ${MOVES})
# Every block's per-operation latencies and initiation intervals at once.
chip_test(sweep.operation_latencies chip ${SW} --
          --set accel.control.issue_cycles=3 --set accel.control.commit_cycles=2 --set accel.dma.setup_cycles=20
          --set accel.kd.constructor.issue_interval=2 --set accel.kd.search.bucket_unit_pipeline_cycles=9
          --set accel.kd.search.dispatch_cycles=3 --set accel.kd.search.line_issue_interval=2
          --set accel.kd.search.top_cache.tag_cycles=2 --set accel.kd.search.bucket_cache.read_latency=2
          --set accel.kd.search.bucket_cache.banks=2 --set accel.pqr.ncache.read_latency=3 --set accel.pqr.ncache.tag_cycles=2
          --set accel.pqr.bfifo.in_per_cycle=2 --set accel.pqr.qid.check_cycles=3 --set accel.tree.init_burst_entries=2
          --set accel.min_connect.ii=2 --set accel.min_connect.compare_cycles=3 --set accel.collision.request_cycles=3
          --set accel.collision.response_cycles=2 --set accel.collision.traversal_setup_cycles=9 --set accel.collision.state_check_cycles=4
          ${MOVES})
chip_test(sweep.arm_collision_latencies chip 5d-arm 3 1500 --
          --set accel.collision.sincos_cycles=9 --set accel.collision.fk_link_cycles=5 --set accel.collision.interpolate_cycles=4
          --set accel.collision.edge_setup_cycles=12 --set accel.min_connect.distance_cycles=6 --set accel.pqr.ncache.enabled=false ${MOVES})
chip_test(capacity.heap_spills chip ${SW} -- --set accel.heap_mem.size=64 ${MOVES} --counter-positive accel.tree.spill_pushes)
chip_test(capacity.point_memory_spills chip ${SW} -- --set accel.point_mem.size=16K
          ${MOVES} --counter-positive accel.point_mem.spilled_accesses)
chip_test(capacity.neighbour_lists_stream_through chip ${SW} -- --set accel.pqr.ncache.size=64
          ${MOVES} --counter-positive accel.pqr.ncache.spills)
chip_test(sweep.quantum_and_dmi chip ${SW} -- --set core.quantum_ns=10 --set core.dmi=false CHECKS --expect-path)
chip_test(discrete_edges chip 2d-city 5 6000 --edge-check discrete:0.5 CHECKS --expect-path)

# Golden timing: the whole JSON (cycles, every counter) of a few runs against the recorded one,
# so a change that moves simulated time by accident shows (timing_golden.sh says how to update).
set(TG ${CMAKE_CURRENT_SOURCE_DIR}/timing_golden.sh)
foreach(case "2d-maze.pqr;2d-maze;asic-tigris+pqr" "2d-city.tigris;2d-city;asic-tigris" "3d-drone.pqr;3d-drone;asic-tigris+pqr")
  list(GET case 0 name)
  list(GET case 1 wl)
  list(GET case 2 preset)
  add_test(NAME chip.timing_golden.${name} COMMAND ${TG} ${VPX} ${OUT} ${name} --workload ${wl} --samples 3000 --seed 3 --preset ${preset})
  set_tests_properties(chip.timing_golden.${name} PROPERTIES LABELS "chip" TIMEOUT 300)
endforeach()
add_test(NAME chip.timing_golden.knobs COMMAND ${TG} ${VPX} ${OUT} knobs --workload 2d-maze --samples 3000 --seed 7
         --set accel.state_mem.ports=2 --set accel.point_mem.read_latency=3 --set accel.kd.search.bucket_units=8
         --set accel.dma.burst_bytes=8)
set_tests_properties(chip.timing_golden.knobs PROPERTIES LABELS "chip" TIMEOUT 300)
# Arborist on the Toolbox preset (107 trees: splits, overrides, hibernations, reactivations): the
# Manager's, Split Detector's and Commit Arbiter's timing.
add_test(NAME chip.timing_golden.arborist COMMAND ${TG} ${VPX} ${OUT} arborist --workload 2d-city --samples 3000
         --seed 2 --preset asic-tigris+pqr+toolbox --planner arborist)
set_tests_properties(chip.timing_golden.arborist PROPERTIES LABELS "chip" TIMEOUT 300)

# Counters per tree and per block: one group per created tree summing to the Manager's totals,
# the average active trees and the Tree Units' utilisation, as the DMA snapshot holds them.
add_test(NAME chip.arborist.counters_per_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/counters_consistent.sh ${VPX} ${OUT}
         --workload 2d-city --samples 3000 --seed 2 --planner arborist)
set_tests_properties(chip.arborist.counters_per_tree PROPERTIES LABELS "chip" TIMEOUT 300)

# Real maps where ../shared/workloads has them.
if(EXISTS "${ARBORIST_WORKLOAD_DATA}/boston_city/Boston_0_1024.map")
  set(D ${ARBORIST_WORKLOAD_DATA})
  chip_test(real.boston chip 2d-city 1 20000 --map ${D}/boston_city/Boston_0_1024.map CHECKS --expect-path)
  chip_test(real.maze512 chip 2d-maze 1 20000 --map ${D}/maze512/maze512-32-9.map CHECKS --expect-path)
  chip_test(real.freiburg chip 3d-drone 1 20000 --map ${D}/rtrbench_freiburg3d/freiburg.map CHECKS --expect-path)
  chip_test(real.geb079 chip 3d-drone 2 20000 --map ${D}/octomap_geb079/geb079.bt CHECKS --expect-path)
  chip_test(real.arm5_mapc chip 5d-arm 1 10000 --map ${D}/rtrbench_arm/Map-C.txt CHECKS --expect-path)
  chip_test(real.arm7_mapf chip 7d-arm 1 3000 --map ${D}/rtrbench_arm/Map-F.txt CHECKS --expect-path)
  set_property(TEST chip.real.boston chip.real.maze512 chip.real.freiburg chip.real.geb079 chip.real.arm5_mapc
               chip.real.arm7_mapf APPEND PROPERTY LABELS real-data)
endif()

# Register-level behaviour from firmware: good and bad queries, error codes, no path.
get_property(FW_DIR GLOBAL PROPERTY ARBORIST_FIRMWARE_DIR)
add_test(NAME chip.firmware_error_codes COMMAND ${EXPECT} 0 "accel_errors: 57 of 57 cases as specified"
         ${VPX} run --firmware ${FW_DIR}/accel_errors/accel_errors.elf)
add_test(NAME chip.error.map_memory COMMAND ${EXPECT} 1 "CAPACITY_MAP_MEMORY" ${VPX} run --workload 2d-city --samples 500 --set accel.map_mem.size=64K)
add_test(NAME chip.error.state_table COMMAND ${EXPECT} 1 "CAPACITY_STATE_TABLE" ${VPX} run --workload 2d-city --samples 5000 --set accel.state_mem.size=16K)
add_test(NAME chip.error.kd_memory COMMAND ${EXPECT} 1 "CAPACITY_KD_MEMORY" ${VPX} run --workload 2d-city --samples 5000 --set accel.kd.tree_mem.size=4K)
add_test(NAME chip.error.point_memory_without_spill COMMAND ${EXPECT} 1 "CAPACITY_POINT_MEMORY" ${VPX} run --workload 2d-city --samples 3000 --plan-flags 4 --set accel.point_mem.size=16K)
add_test(NAME chip.error.heap_without_spill COMMAND ${EXPECT} 1 "CAPACITY_HEAP" ${VPX} run --workload 2d-maze --seed 7 --samples 4000 --plan-flags 4 --set accel.heap_mem.size=64)
add_test(NAME chip.start_while_busy COMMAND ${EXPECT} 0 "second START: START_WHILE_BUSY" ${VPX} run --workload 2d-city --samples 500 --plan-flags 2)
add_test(NAME chip.polling COMMAND ${EXPECT} 0 "plan: (path of|no path)" ${VPX} run --workload 2d-city --samples 500 --plan-flags 1)
add_test(NAME chip.params_preset COMMAND ${EXPECT} 0 "accel.pqr.ncache.enabled +false" ${VPX} params --preset asic-tigris)
add_test(NAME chip.unknown_preset COMMAND ${EXPECT} 2 "unknown preset" ${VPX} params --preset nope)
# Each block's model behind its interface comes from accel.<block>.model; tlm is the only one.
add_test(NAME chip.block_model_tlm COMMAND ${EXPECT} 0 "accel.collision.model +tlm" ${VPX} params)
add_test(NAME chip.block_model_unknown COMMAND ${EXPECT} 2 "accel.kd.model=rtl: unknown block model"
         ${VPX} run --workload 2d-city --samples 500 --set accel.kd.model=rtl)
add_test(NAME chip.unfinished_query COMMAND sh -c "mkdir -p ${OUT} && ${EXPECT} 5 'time limit' ${VPX} run --workload 2d-city --samples 3000 --max-time 1ms --json ${OUT}/unf.json && test \"$(${AJ} get ${OUT}/unf.json error)\" = UNFINISHED")
set_tests_properties(chip.unfinished_query PROPERTIES LABELS "chip" TIMEOUT 300)
add_test(NAME chip.one_sample COMMAND ${EXPECT} 2 "--samples 1: the connection radius" ${VPX} run --workload 2d-city --samples 1)
add_test(NAME chip.bad_sample_file COMMAND ${EXPECT} 2 "/no/such/samples" ${VPX} run --workload 2d-city --samples-in /no/such/samples)
add_test(NAME chip.deterministic_json COMMAND sh -c "mkdir -p ${OUT} && ${VPX} run --workload 2d-maze --samples 3000 --seed 5 --quiet --json ${OUT}/det1.json && ${VPX} run --workload 2d-maze --samples 3000 --seed 5 --quiet --json ${OUT}/det2.json && cmp ${OUT}/det1.json ${OUT}/det2.json")
set_tests_properties(chip.firmware_error_codes chip.error.map_memory chip.error.state_table chip.error.kd_memory
                     chip.error.point_memory_without_spill chip.error.heap_without_spill chip.start_while_busy
                     chip.polling chip.params_preset chip.unknown_preset chip.block_model_tlm chip.block_model_unknown
                     chip.one_sample chip.bad_sample_file chip.deterministic_json
                     PROPERTIES LABELS "chip" TIMEOUT 300)
# Speed switches never change simulated time: the whole JSON (cycles, every counter) is the
# same with a 10 ns quantum and no DMI as with the defaults.
# Runs with other speed settings give the same result; only the provenance (it records them) differs.
set(SAME_RESULT ${CMAKE_CURRENT_SOURCE_DIR}/same_result.sh)
add_test(NAME chip.timing_independent_of_quantum_and_dmi COMMAND sh -c "mkdir -p ${OUT} && ${VPX} run --workload 2d-city --samples 3000 --seed 9 --quiet --json ${OUT}/q1.json && ${VPX} run --workload 2d-city --samples 3000 --seed 9 --quiet --set core.quantum_ns=10 --set core.dmi=false --json ${OUT}/q2.json && ${VPX} run --workload 2d-city --samples 3000 --seed 9 --quiet --set core.quantum_ns=100000 --json ${OUT}/q3.json && ${SAME_RESULT} ${OUT}/q1.json ${OUT}/q2.json ${OUT}/q3.json")
set_tests_properties(chip.timing_independent_of_quantum_and_dmi PROPERTIES LABELS "chip" TIMEOUT 300)
# The firmware's side too: polling STATUS while the query runs, and the register-level checks
# (reads while BUSY, START while busy, ABORT) end with the same instructions, cycles and
# simulated time whatever the quantum and DMI (register accesses while BUSY synchronise).
set(SAME ${CMAKE_SOURCE_DIR}/tests/vp/soc/same_timing.sh)
set(SPEED_SETTINGS "core.dmi=true core.quantum_ns=1000" "core.dmi=false core.quantum_ns=1000"
                   "core.dmi=true core.quantum_ns=10" "core.dmi=false core.quantum_ns=10"
                   "core.dmi=true core.quantum_ns=100000")
add_test(NAME chip.polling_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 3000 --seed 9 --plan-flags 1" ${SPEED_SETTINGS})
add_test(NAME chip.interrupt_mid_burst_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 3000 --seed 9 --plan-flags 8" ${SPEED_SETTINGS})
add_test(NAME chip.arborist_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 3000 --seed 9 --planner arborist --plan-flags 1" ${SPEED_SETTINGS})
add_test(NAME chip.arborist_interrupt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-maze --samples 3000 --seed 4 --planner arborist --plan-flags 8" ${SPEED_SETTINGS})
add_test(NAME chip.bfmt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 3000 --seed 9 --planner bfmt --plan-flags 1" ${SPEED_SETTINGS})
add_test(NAME chip.bfmt_interrupt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-maze --samples 3000 --seed 1 --planner bfmt --plan-flags 8" ${SPEED_SETTINGS})
add_test(NAME chip.iafmt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 1500 --seed 1 --planner iafmt --iterations 2 --plan-flags 1"
                 ${SPEED_SETTINGS})
add_test(NAME chip.iabfmt_interrupt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 3d-drone --samples 1000 --seed 2 --planner iabfmt --iterations 2 --plan-flags 8"
                 ${SPEED_SETTINGS})
add_test(NAME chip.iafmt_json_independent_of_quantum_and_dmi COMMAND sh -c "mkdir -p ${OUT} && ${VPX} run --workload 2d-maze --samples 3000 --seed 2 --planner iafmt --iterations 2 --quiet --json ${OUT}/iq1.json && ${VPX} run --workload 2d-maze --samples 3000 --seed 2 --planner iafmt --iterations 2 --quiet --set core.quantum_ns=10 --set core.dmi=false --json ${OUT}/iq2.json && ${VPX} run --workload 2d-maze --samples 3000 --seed 2 --planner iafmt --iterations 2 --quiet --set core.quantum_ns=100000 --json ${OUT}/iq3.json && ${SAME_RESULT} ${OUT}/iq1.json ${OUT}/iq2.json ${OUT}/iq3.json")
# The host build's handshake too: the chip's wait for the core, the core's build, its KD_READY.
add_test(NAME chip.kd_host_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 1000 --seed 1 --planner iafmt --iterations 2 --kd-build host"
                 ${SPEED_SETTINGS})
add_test(NAME chip.kd_host_interrupt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 3d-drone --samples 1000 --seed 2 --planner bfmt --kd-build host --plan-flags 8"
                 ${SPEED_SETTINGS})
set_tests_properties(chip.iafmt_timing_independent_of_quantum chip.iabfmt_interrupt_timing_independent_of_quantum
                     chip.iafmt_json_independent_of_quantum_and_dmi chip.kd_host_timing_independent_of_quantum
                     chip.kd_host_interrupt_timing_independent_of_quantum PROPERTIES LABELS "chip" TIMEOUT 300)
set_tests_properties(chip.arborist_timing_independent_of_quantum chip.arborist_interrupt_timing_independent_of_quantum
                     chip.bfmt_timing_independent_of_quantum chip.bfmt_interrupt_timing_independent_of_quantum
                     PROPERTIES LABELS "chip" TIMEOUT 300)
# --svg draws the chip's trees from the trees dump the firmware asked for: several trees (one
# colour each), the path; a bad --svg path is refused before any work, leaving no --json.
add_test(NAME chip.svg_trees COMMAND sh -c "mkdir -p ${OUT} && rm -f ${OUT}/trees.svg && ${VPX} run --workload 2d-city --samples 3000 --seed 2 --planner arborist --quiet --svg ${OUT}/trees.svg && grep -q '<polyline' ${OUT}/trees.svg && grep -q 'stroke=\"#1f77b4\"' ${OUT}/trees.svg && grep -q 'stroke=\"#ff7f0e\"' ${OUT}/trees.svg && grep -q 'arborist on the chip cost' ${OUT}/trees.svg")
add_test(NAME chip.svg_bad_path COMMAND sh -c "mkdir -p ${OUT} && rm -f ${OUT}/svgbad.json && ${EXPECT} 2 '--svg /no/such/folder/t.svg' ${VPX} run --workload 2d-city --samples 500 --json ${OUT}/svgbad.json --svg /no/such/folder/t.svg && test ! -e ${OUT}/svgbad.json")
set_tests_properties(chip.svg_trees chip.svg_bad_path PROPERTIES LABELS "chip" TIMEOUT 300)
# Capacity outcomes of the multi-tree layer: more trees than Tree Units, a heap too small.
add_test(NAME chip.error.more_trees_than_units COMMAND ${EXPECT} 1 "NUM_TREES 8 is outside 1..1"
         ${VPX} run --workload 2d-city --samples 500 --planner arborist --preset asic-tigris+pqr)
add_test(NAME chip.error.arborist_heap_without_spill COMMAND ${EXPECT} 1 "CAPACITY_HEAP"
         ${VPX} run --workload 2d-maze --seed 7 --samples 4000 --planner arborist --plan-flags 4 --set accel.heap_mem.size=64)
# BFMT* needs two Tree Units and room for two state tables (5002 nodes: 80 KiB each).
add_test(NAME chip.error.bfmt_one_tree_unit COMMAND ${EXPECT} 1 "BAD_CONFIG: VARIANT BFMT runs two trees and needs 2 Tree Units"
         ${VPX} run --workload 2d-city --samples 500 --planner bfmt --preset asic-tigris+pqr)
add_test(NAME chip.error.bfmt_state_tables COMMAND ${EXPECT} 1 "CAPACITY_STATE_TABLE: 5002 nodes in two state tables"
         ${VPX} run --workload 2d-city --samples 5000 --planner bfmt --set accel.state_mem.size=128K)
set_tests_properties(chip.error.more_trees_than_units chip.error.arborist_heap_without_spill chip.error.bfmt_one_tree_unit
                     chip.error.bfmt_state_tables PROPERTIES LABELS "chip" TIMEOUT 300)
add_test(NAME chip.interrupt_mid_burst COMMAND ${EXPECT} 0 "plan: [1-9][0-9]* loop iterations before the interrupt"
         ${VPX} run --workload 2d-maze --samples 2000 --seed 4 --plan-flags 8)
add_test(NAME chip.abort_mid_search_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-maze --samples 4000 --seed 7 --plan-flags 16" ${SPEED_SETTINGS})
add_test(NAME chip.abort_mid_search COMMAND sh -c "mkdir -p ${OUT} && ${EXPECT} 1 'plan: error ABORTED' ${VPX} run --workload 2d-maze --samples 4000 --seed 7 --plan-flags 16 --quiet --json ${OUT}/ab1.json && ${EXPECT} 1 'plan: error ABORTED' ${VPX} run --workload 2d-maze --samples 4000 --seed 7 --plan-flags 16 --quiet --set core.quantum_ns=100000 --json ${OUT}/ab2.json && test \"$(${AJ} get ${OUT}/ab1.json search.cycles)\" -gt 0 && ${SAME_RESULT} ${OUT}/ab1.json ${OUT}/ab2.json")
add_test(NAME chip.accel_errors_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} ${FW_DIR}/accel_errors/accel_errors.elf ${SPEED_SETTINGS})
set_tests_properties(chip.polling_timing_independent_of_quantum chip.accel_errors_timing_independent_of_quantum
                     chip.interrupt_mid_burst_timing_independent_of_quantum chip.interrupt_mid_burst
                     chip.abort_mid_search_timing_independent_of_quantum chip.abort_mid_search
                     PROPERTIES LABELS "chip" TIMEOUT 300)

# --timeline: the trace parses, has a track per block and unit, is deterministic, changes no
# result, and a path that cannot be written is refused after the result is written.
add_test(NAME chip.timeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/timeline.sh ${VPX} ${OUT} --workload 2d-city
         --samples 1000 --planner arborist --preset asic-tigris+pqr+toolbox)
set_tests_properties(chip.timeline PROPERTIES LABELS "chip" TIMEOUT 300)
# --trace: the VCD gains the accelerator's phase, busy and per-block busy units, the result unchanged.
add_test(NAME chip.trace_accel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trace_accel.sh ${VPX} ${OUT} --workload 2d-maze
         --samples 3000 --planner arborist --preset arborist-accel)
set_tests_properties(chip.trace_accel PROPERTIES LABELS "chip" TIMEOUT 300)

# The Look-ahead Planning Engine and the HQD on (preset arborist-accel, L the workload's): FMT*,
# Arborist and BFMT* against their golden planners on the five workloads, every commit the
# sequential planner's, with speculation really issued (accel.lpe.rob.issued). Default suite:
# one seed per workload at a small N; chip-long: ten seeds at the paper's N.
set(ACCEL --chip-base --preset=arborist-accel)
set(LPE_SMALL 2d-city:4000 2d-maze:4000 3d-drone:3000 5d-arm:1500 7d-arm:1000)
set(LPE_PAPER 2d-city:20000 2d-maze:20000 3d-drone:20000 5d-arm:10000 7d-arm:10000)
foreach(pl fmt arborist bfmt)
  foreach(wn ${LPE_SMALL})
    string(REPLACE ":" ";" wn ${wn})
    list(GET wn 0 wl)
    list(GET wn 1 n)
    chip_test(lpe.${pl}.${wl} chip ${wl} 3 ${n}
              CHECKS ${ACCEL} --planner ${pl} --expect-path --counter-positive accel.lpe.rob.issued)
  endforeach()
  foreach(wn ${LPE_PAPER})
    string(REPLACE ":" ";" wn ${wn})
    list(GET wn 0 wl)
    list(GET wn 1 n)
    foreach(seed RANGE 1 10)
      # BFMT*'s two state tables of 20k nodes outgrow the preset's state memory.
      chip_test(lpe-paper-n.${pl}.${wl}.seed${seed} chip-long ${wl} ${seed} ${n} -- --set accel.state_mem.size=2M
                CHECKS ${ACCEL} --planner ${pl} --expect-path)
    endforeach()
  endforeach()
endforeach()
# Arborist's exact mode: FMT*'s expansions on the Tree Units' buffers, equal to golden FMT*'s
# (the golden arborist-exact is FMT*; tests/unit, ArboristExactIsFmt) on the five workloads;
# MAX_TREE, L and the knobs move cycles only.
set(EX --planner arborist-exact --expect-path)
foreach(wn ${LPE_SMALL})
  string(REPLACE ":" ";" wn ${wn})
  list(GET wn 0 wl)
  list(GET wn 1 n)
  chip_test(exact.${wl} chip ${wl} 3 ${n} CHECKS ${ACCEL} ${EX} --counter-positive accel.lpe.exact.in_flight_sum)
endforeach()
foreach(wn ${LPE_PAPER})
  string(REPLACE ":" ";" wn ${wn})
  list(GET wn 0 wl)
  list(GET wn 1 n)
  foreach(seed RANGE 1 10)
    chip_test(exact-paper-n.${wl}.seed${seed} chip-long ${wl} ${seed} ${n} CHECKS ${ACCEL} ${EX})
  endforeach()
endforeach()
chip_test(exact.one_tree chip 2d-maze 4 4000 --max-trees 1 CHECKS ${ACCEL} ${EX})
chip_test(exact.three_trees_l1 chip 2d-city 4 4000 --max-trees 3 -- --lookahead 1 CHECKS ${ACCEL} ${EX} --cycles-differ)
chip_test(exact.knobs chip 3d-drone 2 2000 -- --set accel.lpe.validate_cycles=3 --set accel.kd.search.bucket_units=16
          CHECKS ${ACCEL} ${EX} --cycles-differ)
chip_test(exact.quantum_and_dmi chip 2d-maze 8 3000 -- --set core.quantum_ns=10 --set core.dmi=false
          CHECKS ${ACCEL} ${EX} --cycles-same)
add_test(NAME chip.exact.needs_lookahead
         COMMAND ${EXPECT} 1 "ARBORIST_EXACT commits through the reorder buffers" ${VPX} run --workload 2d-city
                 --samples 500 --planner arborist-exact --preset arborist-accel --lookahead 0)
set_tests_properties(chip.exact.needs_lookahead PROPERTIES LABELS "chip" TIMEOUT 120)
# The informed anytime variants on the LPE: each iteration's search speculates.
foreach(pl iafmt iabfmt)
  chip_test(lpe.${pl}.2d-maze chip 2d-maze 2 2000 --iterations 2
            CHECKS ${ACCEL} --planner ${pl} --expect-path --counter-positive accel.lpe.rob.issued)
  chip_test(lpe.${pl}.3d-drone chip 3d-drone 3 1500 --iterations 2
            CHECKS ${ACCEL} --planner ${pl} --expect-path --counter-positive accel.lpe.rob.issued)
endforeach()
# Results are invariant under L (0 is the sequential datapath), the Query Filter's discard,
# the HQD's sets and the LPE's own knobs; each of these moves cycles against the preset alone.
foreach(L 0 1 2 15)
  chip_test(lpe.fmt.l${L} chip 2d-maze 4 4000 -- --lookahead ${L} CHECKS ${ACCEL} --expect-path --cycles-differ)
  chip_test(lpe.arborist.l${L} chip 2d-city 4 3000 -- --lookahead ${L} CHECKS ${ACCEL} ${ARB} --cycles-differ)
  chip_test(lpe.bfmt.l${L} chip 2d-maze 4 4000 -- --lookahead ${L} CHECKS ${ACCEL} ${BF} --cycles-differ)
endforeach()
# The workload's L is the default: stating it changes nothing.
chip_test(lpe.arborist.l_default chip 2d-city 4 3000 -- --lookahead 5 CHECKS ${ACCEL} ${ARB} --cycles-same)
set(LMOVES CHECKS ${ACCEL} ${ARB} --cycles-differ)
chip_test(lpe.arborist.discard_off chip 3d-drone 2 2000 -- --discard off ${LMOVES})
chip_test(lpe.arborist.hqd_one_set chip 2d-city 2 3000 -- --hqd-sets 1 ${LMOVES})
chip_test(lpe.arborist.hqd_sets_param chip 2d-maze 2 3000 -- --set accel.kd.hqd.sets=16
          --set accel.kd.hqd.history_entries=16 ${LMOVES})
chip_test(lpe.arborist.knobs chip 2d-maze 5 4000 -- --set accel.lpe.validate_cycles=4
          --set accel.lpe.flush_cycles=3 --set accel.control.issue_cycles=2 ${LMOVES})
chip_test(lpe.arborist.pin_share chip 5d-arm 2 1000 -- --set accel.lpe.pin_share=5
          ${LMOVES} --counter-positive accel.lpe.rob.pin_stalls)
chip_test(lpe.arborist.small_ring chip 2d-city 5 4000 -- --set accel.pqr.ncache.size=1K
          ${LMOVES} --counter-positive accel.pqr.ncache.pinned_skips)
chip_test(lpe.fmt.small_rob chip 2d-city 5 4000 -- --set accel.lpe.rob_bytes=32 --lookahead 3
          CHECKS ${ACCEL} --expect-path --cycles-differ --counter-positive accel.lpe.rob.window_full)
chip_test(lpe.fmt.substrate chip 3d-drone 3 2000 -- --set accel.kd.search.top_tree_units=8
          --set accel.kd.search.bucket_units=8 --set accel.min_connect.units=2 --set accel.collision.units=2
          CHECKS ${ACCEL} --expect-path --cycles-differ)
chip_test(lpe.bfmt.knobs chip 3d-drone 4 2000 -- --set accel.lpe.validate_cycles=5 --set accel.lpe.pin_share=10
          CHECKS ${ACCEL} ${BF} --cycles-differ)
# Quantum and DMI with speculation in flight: the same cycles as the preset alone.
chip_test(lpe.arborist.quantum_and_dmi chip 2d-maze 8 3000 -- --set core.quantum_ns=10 --set core.dmi=false
          CHECKS ${ACCEL} ${ARB} --cycles-same)
chip_test(lpe.fmt.quantum_and_dmi chip 2d-city 8 4000 -- --set core.quantum_ns=100000
          CHECKS ${ACCEL} --expect-path --cycles-same)
chip_test(lpe.bfmt.quantum_and_dmi chip 3d-drone 8 2000 -- --set core.quantum_ns=10 --set core.dmi=false
          CHECKS ${ACCEL} ${BF} --cycles-same)
# The firmware's timing with speculation in flight: the same instructions, cycles and simulated
# time whatever the quantum and DMI, polling and by interrupt.
add_test(NAME chip.lpe_fmt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX} "--workload 2d-city --samples 3000 --seed 9 --preset arborist-accel --plan-flags 1"
                 ${SPEED_SETTINGS})
add_test(NAME chip.lpe_arborist_interrupt_timing_independent_of_quantum
         COMMAND ${SAME} ${VPX}
                 "--workload 2d-maze --samples 3000 --seed 4 --planner arborist --preset arborist-accel --plan-flags 8"
                 ${SPEED_SETTINGS})
set_tests_properties(chip.lpe_fmt_timing_independent_of_quantum chip.lpe_arborist_interrupt_timing_independent_of_quantum
                     PROPERTIES LABELS "chip" TIMEOUT 600)
# LOOKAHEAD programmed beyond the reorder buffer, or for a variant the LPE does not run, is
# refused with BAD_CONFIG naming LOOKAHEAD; a chip without the LPE refuses any L > 0.
# (A variant outside the LPE's mask: tests/vp/control, QueryDecoder.Lookahead*.)
add_test(NAME chip.lpe.lookahead_beyond_rob
         COMMAND ${EXPECT} 1 "LOOKAHEAD 16 exceeds CAPS.MAX_LOOKAHEAD 15" ${VPX} run --workload 2d-city --samples 500
                 --preset arborist-accel --lookahead 16)
add_test(NAME chip.lpe.lookahead_without_lpe
         COMMAND ${EXPECT} 1 "LOOKAHEAD 1 exceeds CAPS.MAX_LOOKAHEAD 0" ${VPX} run --workload 2d-city --samples 500
                 --preset asic-tigris+pqr+toolbox --lookahead 1)
add_test(NAME chip.lpe.lookahead_not_a_number
         COMMAND ${EXPECT} 2 "--lookahead x: expected an integer from 0 to 255" ${VPX} run --workload 2d-city
                 --samples 500 --preset arborist-accel --lookahead x)
set_tests_properties(chip.lpe.lookahead_beyond_rob chip.lpe.lookahead_without_lpe chip.lpe.lookahead_not_a_number
                     PROPERTIES LABELS "chip" TIMEOUT 120)
