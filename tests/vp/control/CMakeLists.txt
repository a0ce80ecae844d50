set_property(DIRECTORY PROPERTY LABELS vp)
# The query decoder: registers to a checked QueryConfig, no SystemC kernel involved.
arborist_test(vp_query_decoder_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/query_decoder_test.cpp
              LIBS arborist_vp_control LABELS unit TIMEOUT 60)
# The control layer with stub blocks behind the blocks' interfaces: FMT* on a hand-made
# roadmap, error responses, Arborist's split. Every test case runs in its own process.
arborist_test(vp_control_stub_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/control_stub_test.cpp
              LIBS arborist_vp_control LABELS unit TIMEOUT 60 SC_MAIN)
