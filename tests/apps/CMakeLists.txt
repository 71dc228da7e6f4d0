# Tests of the programs and what they are built from: the trace assembler (unit), the nodes of the
# LCM loop over memq:// (unit), and the real binaries from NHMS_BIN_DIR over udpm.
nhms_add_test(trace_assembler_test SOURCES trace_assembler_test.cc LIBS nhms_experiment)
nhms_add_test(nodes_test SOURCES nodes_test.cc LIBS nhms_nodes nhms_experiment)
