# tools/opcfg, the configuration format (docs/CONFIG.md): parsing, writing,
# every class of bad file, against the firmware's parameter table; and its
# copy of the operator-input limits against pitch_validate(). Linked with
# the host build of the firmware (ASan + UBSan).
OPCFG_TESTS := $(TEST_DIR)/opcfg/test_opcfg $(TEST_DIR)/opcfg/test_opcfg_limits
$(OPCFG_TESTS): $(TEST_DIR)/opcfg/%: tests/opcfg/%.c tools/opcfg/opcfg.c tools/opcfg/opcfg.h \
                firmware/proto/proto_units.h \
                $(HOST_LIB) $(HOST_BSP_LIB)
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_CFLAGS) -Itools $< tools/opcfg/opcfg.c $(HOST_LIB) $(HOST_BSP_LIB) \
	    $(CMOCKA_LIBS) -lm -o $@
TEST_BINS += $(OPCFG_TESTS)
