set_property(DIRECTORY PROPERTY LABELS vp)
# The query decoder: registers to a checked QueryConfig, no SystemC kernel involved.
arborist_test(vp_query_decoder_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/query_decoder_test.cpp
              LIBS arborist_vp_control LABELS unit TIMEOUT 60)
