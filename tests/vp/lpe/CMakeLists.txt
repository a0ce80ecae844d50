# The Look-ahead Planning Engine's reorder buffer (vp/lpe): the ring's sequence numbers, its
# window, wrap-around and flushes, its parameters. The scheduler's tests run the whole chip
# (tests/vp/accel, chip.lpe.*) and the control layer on stub blocks (tests/vp/control).
set_property(DIRECTORY PROPERTY LABELS vp)
arborist_test(vp_lpe_reorder_buffer_test SOURCES reorder_buffer_test.cpp LIBS arborist_vp_lpe LABELS unit)
