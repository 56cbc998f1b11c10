# The FMU (docs/FMU.md): tests/fmu/test_fmu.sh runs host_sim for the
# reference CSVs and then test_fmu_import, a small FMI 2.0 importer in C
# (unzip, modelDescription.xml checked with libxml2, dlopen, co-simulation).
FMU_IMPORT := $(TEST_DIR)/fmu/test_fmu_import
FMU_IMPORT_SRCS := tests/fmu/test_fmu_import.c tests/fmu/md_check.c tests/fmu/fmu_load.c
$(FMU_IMPORT): $(FMU_IMPORT_SRCS) tests/fmu/md_check.h tests/fmu/fmu_load.h $(wildcard fmu/fmi2/*.h)
	@mkdir -p $(dir $@)
	@echo "  CC [test] $@"
	$(Q)$(HOST_CC) -std=c11 -O1 -g $(WARN) $(SAN) -D_GNU_SOURCE -Ifmu -Itests/fmu \
	    $(shell xml2-config --cflags) $(FMU_IMPORT_SRCS) \
	    $(shell xml2-config --libs) $(CMOCKA_LIBS) -lm -o $@
all: $(FMU_FILE) $(FMU_IMPORT)
TEST_SCRIPTS += tests/fmu/test_fmu.sh
