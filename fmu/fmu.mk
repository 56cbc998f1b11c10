# The FMI 2.0 Co-Simulation FMU of the host build (docs/FMU.md):
#   make fmu  ->  $(VBUILD)/rtrotor.fmu, a zip of
#     modelDescription.xml             written by fmu_gen from the firmware's
#                                      catalog, scenarios and parameter table
#     binaries/linux64/rtrotor.so      the FMI functions (fmu.c, fmu_link.c,
#                                      the generated fmu_md.c): no model in it
#     binaries/linux64/rtrotor_worker  the model: host_sim's objects and
#                                      fmu_worker.c, one process per instance
# The worker and the generator link the same optimised objects as host_sim
# ($(SIM_DIR)), so an FMU run and a host_sim run agree to the last bit.
FMU_DIR     := $(VBUILD)/fmu
FMU_STAGE   := $(FMU_DIR)/stage
FMU_BINDIR  := $(FMU_STAGE)/binaries/linux64
FMU_FILE    := $(VBUILD)/rtrotor.fmu
FMU_SO      := $(FMU_BINDIR)/rtrotor.so
FMU_WORKER  := $(FMU_BINDIR)/rtrotor_worker
FMU_GEN     := $(FMU_DIR)/fmu_gen
FMU_MD_XML  := $(FMU_STAGE)/modelDescription.xml
FMU_MD_C    := $(FMU_DIR)/gen/fmu_md.c

FMU_FW_OBJS := $(patsubst %.c,$(SIM_DIR)/%.o,$(FW_SRCS) $(HOST_BSP_SRCS))
FMU_SO_SRCS := fmu/fmu.c fmu/fmu_link.c
FMU_SO_OBJS := $(patsubst fmu/%.c,$(FMU_DIR)/so/%.o,$(FMU_SO_SRCS)) $(FMU_DIR)/so/fmu_md.o
# the shared object: position-independent, only the FMI functions exported
# (fmi2/fmi2Functions.h), no sanitizers (it runs inside someone else's process)
FMU_SO_CFLAGS := -std=c11 -O2 -g -fPIC -fvisibility=hidden $(WARN) -D_GNU_SOURCE -Ifmu

$(FMU_GEN): $(FMU_FW_OBJS) $(SIM_DIR)/fmu/fmu_gen.o $(SIM_DIR)/fmu/fmu_inputs.o
	@mkdir -p $(dir $@)
	@echo "  LD [sim] $@"
	$(Q)$(HOST_CC) $^ -lm -o $@

$(FMU_MD_XML) $(FMU_MD_C) &: $(FMU_GEN)
	@mkdir -p $(dir $(FMU_MD_XML)) $(dir $(FMU_MD_C))
	@echo "  GEN $(FMU_MD_XML)"
	$(Q)$(FMU_GEN) $(FMU_MD_XML) $(FMU_MD_C)

$(FMU_WORKER): $(FMU_FW_OBJS) $(SIM_DIR)/fmu/fmu_worker.o $(SIM_DIR)/fmu/fmu_inputs.o
	@mkdir -p $(dir $@)
	@echo "  LD [sim] $@"
	$(Q)$(HOST_CC) $^ -lm -o $@

$(FMU_DIR)/so/%.o: fmu/%.c $(call flags_stamp,$(FMU_DIR)/so,$(HOST_CC) $(FMU_SO_CFLAGS))
	@mkdir -p $(dir $@)
	@echo "  CC [fmu] $<"
	$(Q)$(HOST_CC) $(FMU_SO_CFLAGS) -MMD -MP -c $< -o $@
$(FMU_DIR)/so/fmu_md.o: $(FMU_MD_C) fmu/fmu_md.h fmu/fmu_ipc.h
	@mkdir -p $(dir $@)
	@echo "  CC [fmu] $<"
	$(Q)$(HOST_CC) $(FMU_SO_CFLAGS) -c $< -o $@

$(FMU_SO): $(FMU_SO_OBJS)
	@mkdir -p $(dir $@)
	@echo "  LD [fmu] $@"
	$(Q)$(HOST_CC) -shared -Wl,-z,defs -Wl,--as-needed $^ -lm -o $@

# zip -X: no extra file attributes (owner, times beyond the zip's own)
$(FMU_FILE): $(FMU_MD_XML) $(FMU_SO) $(FMU_WORKER)
	@echo "  ZIP $@"
	$(Q)rm -f $@.tmp && (cd $(FMU_STAGE) && zip -q -X -r $(abspath $@.tmp) modelDescription.xml binaries) \
	    && mv $@.tmp $@

fmu: $(FMU_FILE)
.PHONY: fmu
