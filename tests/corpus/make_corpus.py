#!/usr/bin/env python3
"""Writes the bad-input corpus: small malformed files, one folder per input format.

Run from anywhere: python3 tests/corpus/make_corpus.py. The files are committed; this script
says how each was made (deterministic: the binary garbage comes from a fixed-seed generator).
Every file here must be refused with exit code 2 and a message naming it (CMakeLists.txt).
"""
import os
import random
import struct

ROOT = os.path.dirname(os.path.abspath(__file__))


def write(fmt, name, data):
    d = os.path.join(ROOT, fmt)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def garbage(seed, n=96):
    r = random.Random(seed)
    return bytes(r.randrange(256) for _ in range(n))


# Moving AI .map (2d-city / 2d-maze --map).
GOOD_ROWS = "........\n" * 8
MAI = "type octile\nheight %s\nwidth %s\nmap\n"
for name, data in {
    "empty.map": "",
    "wrong_magic.map": "tipe octile\nheight 8\nwidth 8\nmap\n" + GOOD_ROWS,
    "truncated_header.map": "type octile\nheight 8\n",
    "truncated_rows.map": MAI % (8, 8) + "........\n" * 3,
    "huge_dimensions.map": MAI % (65536, 65536) + "........\n",
    "height_above_limit.map": MAI % (70000, 8) + GOOD_ROWS,
    "negative_height.map": MAI % (-8, 8) + GOOD_ROWS,
    "zero_width.map": MAI % (8, 0) + GOOD_ROWS,
    "nan_width.map": MAI % (8, "nan") + GOOD_ROWS,
    "inf_height.map": MAI % ("inf", 8) + GOOD_ROWS,
    "overflow_height.map": MAI % ("99999999999999999999", 8) + GOOD_ROWS,
    "unknown_cell.map": MAI % (8, 8) + "........\n" * 4 + "...X....\n" + "........\n" * 3,
    "short_row.map": MAI % (8, 8) + "........\n" * 4 + ".......\n" + "........\n" * 3,
    "missing_map_line.map": "type octile\nheight 8\nwidth 8\n" + GOOD_ROWS,
    "binary.map": garbage(1),
    "binary_rows.map": (MAI % (8, 8)).encode() + garbage(2, 72),
}.items():
    write("movingai_map", name, data)

# Moving AI .scen (beside a good 8x8 map: the test copies base.map to <case>.map).
write("movingai_scen", "base.map", MAI % (8, 8) + GOOD_ROWS)
SC = "version 1\n0\tx.map\t8\t8\t%s\t%s\t%s\t%s\t%s\n"
for name, data in {
    "empty.map.scen": "",
    "wrong_magic.map.scen": "versoin 1\n" + (SC % (1, 1, 6, 6, 7.0)).split("\n", 1)[1],
    "no_scenarios.map.scen": "version 1\n",
    "truncated_line.map.scen": "version 1\n0\tx.map\t8\t8\t1\t1\n",
    "negative_start.map.scen": SC % (-1, 1, 6, 6, 7.0),
    "start_outside_map.map.scen": SC % (9, 1, 6, 6, 7.0),
    "goal_out_of_range.map.scen": SC % (1, 1, 6, 99999999, 7.0),
    "overflow_coordinate.map.scen": SC % (1, 1, 6, "99999999999999999999", 7.0),
    "fractional_coordinate.map.scen": SC % (1.5, 1, 6, 6, 7.0),
    "nan_length.map.scen": SC % (1, 1, 6, 6, "nan"),
    "inf_length.map.scen": SC % (1, 1, 6, 6, "inf"),
    "binary.map.scen": garbage(3),
    "binary_line.map.scen": b"version 1\n" + garbage(4, 64),
}.items():
    write("movingai_scen", name, data)

# RTRBench voxel text (3d-drone --map *.map).
VOX = "X %s %s\nY %s %s\nZ %s %s\n"
for name, data in {
    "empty.map": "",
    "wrong_magic.map": "W 0 9\nY 0 9\nZ 0 9\n1 1 1\n",
    "truncated_header.map": "X 0 9\nY 0 9\n",
    "huge_dimensions.map": VOX % (0, 65535, 0, 65535, 0, 65535),
    "side_above_limit.map": VOX % (0, 70000, 0, 3, 0, 3),
    "negative_extent.map": VOX % (5, 2, 0, 9, 0, 9),
    "nan_bound.map": VOX % (0, "nan", 0, 9, 0, 9),
    "inf_bound.map": VOX % ("-inf", 9, 0, 9, 0, 9),
    "fractional_bound.map": VOX % (0, 9.5, 0, 9, 0, 9),
    "voxel_out_of_range.map": VOX % (0, 9, 0, 9, 0, 9) + "1 1 1\n3 10 2\n",
    "voxel_negative.map": VOX % (0, 9, 0, 9, 0, 9) + "-1 1 1\n",
    "voxel_nan.map": VOX % (0, 9, 0, 9, 0, 9) + "1 nan 1\n",
    "voxel_two_coordinates.map": VOX % (0, 9, 0, 9, 0, 9) + "1 1\n",
    "binary.map": garbage(5),
    "binary_voxels.map": (VOX % (0, 9, 0, 9, 0, 9)).encode() + garbage(6, 64),
}.items():
    write("rtrbench_voxel", name, data)

# OctoMap .bt (3d-drone --map *.bt). A good tree: 16 inner nodes, each the first child of the
# one above, down to the finest level, whose node holds an occupied and a free leaf (18 nodes,
# a 2 x 2 x 2 voxel box).
def bt_header(size=18, res="0.1", id_="OcTree", extra=""):
    return "# Octomap OcTree binary file\nid %s\nsize %s\nres %s\n%sdata\n" % (id_, size, res, extra)


CHAIN = b"\x03\x00" * 15 + b"\x01\x80"
for name, data in {
    "empty.bt": b"",
    "wrong_magic.bt": b"# Octomap ColourTree binary file\nid OcTree\nsize 18\nres 0.1\ndata\n" + CHAIN,
    "no_data_line.bt": "# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.1\n",
    "truncated_tree.bt": bt_header().encode() + CHAIN[:11],
    "size_mismatch.bt": bt_header(size=19).encode() + CHAIN,
    "size_negative.bt": bt_header(size=-18).encode() + CHAIN,
    "size_overflow.bt": bt_header(size="99999999999999999999").encode() + CHAIN,
    "size_zero.bt": bt_header(size=0).encode() + CHAIN,
    "res_nan.bt": bt_header(res="nan").encode() + CHAIN,
    "res_inf.bt": bt_header(res="inf").encode() + CHAIN,
    "res_negative.bt": bt_header(res="-0.1").encode() + CHAIN,
    "res_zero.bt": bt_header(res="0").encode() + CHAIN,
    "res_huge.bt": bt_header(res="1e300").encode() + CHAIN,
    "res_tiny.bt": bt_header(res="1e-300").encode() + CHAIN,
    "id_colour.bt": bt_header(id_="ColorOcTree").encode() + CHAIN,
    "unknown_key.bt": bt_header(extra="depth 16\n").encode() + CHAIN,
    "too_deep.bt": bt_header(size=19).encode() + b"\x03\x00" * 16 + b"\x01\x80",
    # Two chains to opposite corners of the key space: a 65536^3 voxel bounding box.
    "huge_box.bt": bt_header(size=33).encode() + b"\x03\xc0" + b"\x03\x00" * 14 + b"\x01\x00" +
                   b"\xc0\x00" * 14 + b"\x00\x40",
    "binary.bt": garbage(7),
    "binary_tree.bt": bt_header().encode() + garbage(8, 40),
}.items():
    write("octomap_bt", name, data)

# RTRBench arm map (5d-arm --map *.txt): mapX, mapY, then mapX rows of mapY 0/1 values.
ARM_ROWS = ("0 " * 5 + "0\n") * 6
for name, data in {
    "empty.txt": "",
    "wrong_magic.txt": "P5\n6 6\n" + ARM_ROWS,
    "truncated_header.txt": "6\n",
    "truncated_rows.txt": "6\n6\n" + ("0 " * 5 + "0\n") * 2,
    "huge_dimensions.txt": "65536\n65536\n0 0\n",
    "side_above_limit.txt": "70000\n6\n" + ARM_ROWS,
    "negative_side.txt": "-6\n6\n" + ARM_ROWS,
    "zero_side.txt": "6\n0\n" + ARM_ROWS,
    "nan_side.txt": "nan\n6\n" + ARM_ROWS,
    "inf_side.txt": "6\ninf\n" + ARM_ROWS,
    "cell_not_binary.txt": "6\n6\n" + ("0 " * 5 + "0\n") * 3 + "0 0 2 0 0 0\n" + ("0 " * 5 + "0\n") * 2,
    "cell_nan.txt": "6\n6\n" + ("0 " * 5 + "0\n") * 3 + "0 0 nan 0 0 0\n" + ("0 " * 5 + "0\n") * 2,
    "short_row.txt": "6\n6\n" + ("0 " * 5 + "0\n") * 3 + "0 0 0 0 0\n" + ("0 " * 5 + "0\n") * 2,
    "extra_row.txt": "6\n6\n" + ARM_ROWS + "0 0 0 0 0 0\n",
    "binary.txt": garbage(9),
    "binary_rows.txt": b"6\n6\n" + garbage(10, 64),
}.items():
    write("arm_map", name, data)

# RTRBench arm start/goal configurations (5d-arm --cfgs FILE).
def cfgs(dof="5", link="10", tests="1", start="1 1 1 1 1", goal="2 2 2 2 2"):
    return "DOF = %s\nLINK_LENGTH = %s\nNUM_TESTS = %s\nSTART:\n%s\nGOAL:\n%s\n" % (dof, link, tests, start, goal)


for name, data in {
    "empty.txt": "",
    "wrong_magic.txt": "ARM 5\n" + cfgs(),
    "no_start_section.txt": "DOF = 5\nLINK_LENGTH = 10\nNUM_TESTS = 1\n",
    "no_goal_section.txt": "DOF = 5\nLINK_LENGTH = 10\nNUM_TESTS = 1\nSTART:\n1 1 1 1 1\n",
    "missing_key.txt": "DOF = 5\nNUM_TESTS = 1\nSTART:\n1 1 1 1 1\nGOAL:\n2 2 2 2 2\n",
    "unknown_key.txt": "LINKS = 5\n" + cfgs(),
    "dof_zero.txt": cfgs(dof="0"),
    "dof_negative.txt": cfgs(dof="-5"),
    "dof_nan.txt": cfgs(dof="nan"),
    "dof_huge.txt": cfgs(dof="99999999999999999999"),
    "dof_not_the_workloads.txt": cfgs(dof="7", start="1 1 1 1 1 1 1", goal="2 2 2 2 2 2 2"),
    "link_nan.txt": cfgs(link="nan"),
    "link_inf.txt": cfgs(link="inf"),
    "link_negative.txt": cfgs(link="-10"),
    "link_zero.txt": cfgs(link="0"),
    "link_huge.txt": cfgs(link="1e300"),
    "link_tiny.txt": cfgs(link="1e-300"),
    "tests_zero.txt": cfgs(tests="0"),
    "tests_negative.txt": cfgs(tests="-1"),
    "tests_huge.txt": cfgs(tests="1000000"),
    "angle_nan.txt": cfgs(start="1 1 nan 1 1"),
    "angle_inf.txt": cfgs(goal="2 2 2 2 inf"),
    "angle_negative.txt": cfgs(start="1 1 -1 1 1"),
    "angle_out_of_range.txt": cfgs(goal="2 2 7 2 2"),
    "angle_count.txt": cfgs(start="1 1 1 1"),
    "extra_data.txt": cfgs() + "3 3 3 3 3\n",
    "binary.txt": garbage(11),
    "binary_rows.txt": b"DOF = 5\nLINK_LENGTH = 10\nNUM_TESTS = 1\nSTART:\n" + garbage(12, 48),
}.items():
    write("arm_cfgs", name, data)

# Sample files (2d-city --samples-in FILE): one sample per line, the workload's dimensions.
for name, data in {
    "empty.samples": "",
    "comments_only.samples": "# arborist samples\n# nothing else\n",
    "nan.samples": "10 10\nnan 20\n",
    "inf.samples": "10 10\n20 inf\n",
    "negative_inf.samples": "-inf 10\n",
    "overflow.samples": "10 10\n1e999 20\n",
    "three_coordinates.samples": "10 10 10\n",
    "one_coordinate.samples": "10 10\n20\n",
    "outside_map.samples": "10 10\n-5 3\n",
    "beyond_map.samples": "10 10\n2000 30\n",
    "junk_number.samples": "10 10\n20x 30\n",
    "comma_separated.samples": "10,10\n",
    "truncated.samples": "10 10\n10.5 10.25\n12.5 1",  # cut inside "12.5 11.25"
    "truncated_mid_sample.samples": "10 10\n10.5 10.25\n12.",
    "binary.samples": garbage(13),
    "binary_after_header.samples": b"# arborist samples\n10 10\n" + garbage(14, 48),
}.items():
    write("samples", name, data)

# VP config files (arborist-vp run --config FILE): NAME = VALUE lines, # comments.
for name, data in {
    "no_assignment.cfg": "core.dmi\n",
    "unknown_parameter.cfg": "core.frobnicate = 1\n",
    "empty_name.cfg": " = 1\n",
    "bool_bad.cfg": "core.dmi = maybe\n",
    "count_negative.cfg": "accel.kd.search.top_tree_units = -1\n",
    "count_huge.cfg": "accel.kd.search.top_tree_units = 99999999999999999999\n",
    "bytes_suffix_overflow.cfg": "platform.ram.size = 99999999999G\n",
    "bytes_fraction.cfg": "accel.heap_mem.size = 1.5K\n",
    "cycles_nan.cfg": "accel.kd.search.dispatch_cycles = nan\n",
    "time_inf.cfg": "core.quantum_ns = inf\n",
    "time_negative.cfg": "core.quantum_ns = -5\n",
    "hz_zero.cfg": "accel.clock_hz = 0\n",
    "hz_overflow.cfg": "accel.clock_hz = 1e999\n",
    "address_huge.cfg": "core.boot_pc = 0x100000000\n",
    "good_then_bad.cfg": "# a comment\ncore.dmi = false\n\naccel.kd.search.top_tree_units = zero\n",
    "binary.cfg": garbage(15),
}.items():
    write("vp_config", name, data)

# ELF images (arborist-vp run --firmware FILE). A minimal good RV32 executable: one PT_LOAD
# segment of 8 bytes at 0x80000000 (entry), no sections; each case breaks one field.
def elf(ident=None, etype=2, machine=243, entry=0x80000000, phoff=52, shoff=0, phentsize=32, phnum=1,
        shentsize=40, shnum=0, shstrndx=0, phdrs=None, tail=b"", code=b"\x13\x00\x00\x00\x6f\x00\x00\x00"):
    ident = ident if ident is not None else b"\x7fELF\x01\x01\x01" + b"\x00" * 9
    eh = ident + struct.pack("<HHIIIIIHHHHHH", etype, machine, 1, entry, phoff, shoff, 0, 52, phentsize, phnum,
                             shentsize, shnum, shstrndx)
    if phdrs is None:
        phdrs = [(1, 52 + 32, 0x80000000, 0x80000000, len(code), len(code), 5)]
    ph = b"".join(struct.pack("<IIIIIIII", t, off, va, pa, fs, ms, fl, 4) for (t, off, va, pa, fs, ms, fl) in phdrs)
    return eh + ph + code + tail


# A symbol table whose string table link (or a symbol's name) points out of range.
def elf_with_symtab(link=2, name_off=1):
    code = b"\x13\x00\x00\x00\x6f\x00\x00\x00"
    strtab = b"\x00tohost\x00"
    sym = b"\x00" * 16 + struct.pack("<IIIBBH", name_off, 0x80000000, 4, 0x11, 0, 1)
    base = 52 + 32 + len(code)
    sym_off, str_off = base, base + len(sym)
    sh_off = str_off + len(strtab)
    sh = b"\x00" * 40
    sh += struct.pack("<IIIIIIIIII", 0, 1, 6, 0x80000000, 84, len(code), 0, 0, 4, 0)    # .text
    sh += struct.pack("<IIIIIIIIII", 0, 3, 0, 0, str_off, len(strtab), 0, 0, 1, 0)      # .strtab
    sh += struct.pack("<IIIIIIIIII", 0, 2, 0, 0, sym_off, len(sym), link, 1, 4, 16)     # .symtab
    return elf(shoff=sh_off, shnum=4, code=code, tail=sym + strtab + sh)


GOOD = elf()
for name, data in {
    "empty.elf": b"",
    "wrong_magic.elf": b"\x7fELG" + GOOD[4:],
    "text_file.elf": "#!/bin/sh\necho not an elf\n",
    "truncated_ident.elf": GOOD[:10],
    "truncated_header.elf": GOOD[:30],
    "elf64.elf": b"\x7fELF\x02" + GOOD[5:],
    "big_endian.elf": b"\x7fELF\x01\x02" + GOOD[6:],
    "bad_class.elf": b"\x7fELF\x07" + GOOD[5:],
    "wrong_machine.elf": elf(machine=62),
    "relocatable.elf": elf(etype=1),
    "program_headers_beyond_file.elf": elf(phnum=200),
    "program_header_entry_small.elf": elf(phentsize=16),
    "segment_beyond_file.elf": elf(phdrs=[(1, 84, 0x80000000, 0x80000000, 4096, 4096, 5)]),
    "filesz_above_memsz.elf": elf(phdrs=[(1, 84, 0x80000000, 0x80000000, 8, 4, 5)]),
    "segment_wraps.elf": elf(phdrs=[(1, 84, 0xFFFFFFF0, 0xFFFFFFF0, 8, 0x100, 5)]),
    "segment_outside_ram.elf": elf(phdrs=[(1, 84, 0x10000000, 0x10000000, 8, 8, 5)]),
    "segment_huge.elf": elf(phdrs=[(1, 84, 0x80000000, 0x80000000, 8, 0x7FFFFFF8, 5)]),
    "odd_entry.elf": elf(entry=0x80000001),
    "entry_outside_ram.elf": elf(entry=0x10000000),
    "no_program_headers.elf": elf(phnum=0),
    "overlapping_segments.elf": elf(phnum=2, phdrs=[(1, 84, 0x80000000, 0x80000000, 8, 8, 5),
                                                     (1, 84, 0x80000004, 0x80000004, 8, 8, 5)]),
    "section_entry_small.elf": elf(shoff=84, shnum=1, shentsize=8),
    "section_headers_beyond_file.elf": elf(shoff=84, shnum=1000),
    "symtab_link_out_of_range.elf": elf_with_symtab(link=9),
    "symbol_name_out_of_range.elf": elf_with_symtab(name_off=0x7FFF),
    "binary.elf": garbage(16),
    "binary_after_magic.elf": b"\x7fELF" + garbage(17, 92),
}.items():
    write("elf", name, data)
