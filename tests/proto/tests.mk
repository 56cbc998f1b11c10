# The binary protocol end to end: a cmocka test that starts host_sim on a
# pair of pipes and talks to it through tools/link, the client of every tool.
# PROTO_CLIENT_SRCS, PROTO_CLIENT_DEPS: tools/link/tool.mk
PROTO_E2E := $(TEST_DIR)/proto/test_proto_e2e
$(PROTO_E2E): tests/proto/test_proto_e2e.c $(PROTO_CLIENT_DEPS)
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_CFLAGS) -Itools tests/proto/test_proto_e2e.c $(PROTO_CLIENT_SRCS) $(CMOCKA_LIBS) -lm -o $@
TEST_BINS += $(PROTO_E2E)

# The lock-step link under QEMU, run twice and compared (test_qemu_lockstep.sh).
QEMU_LOCKSTEP := $(TEST_DIR)/proto/qemu_lockstep
$(QEMU_LOCKSTEP): tests/proto/qemu_lockstep.c $(PROTO_CLIENT_DEPS)
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_CFLAGS) -Itools tests/proto/qemu_lockstep.c $(PROTO_CLIENT_SRCS) -lm -o $@
all: $(QEMU_LOCKSTEP)
TEST_SCRIPTS += tests/proto/test_qemu_lockstep.sh
