# sensorcmp: decode the firmware's sensor stream, compare runs channel by channel.
TOOLS += sensorcmp
# the catalog and its CSV column rule from the firmware's own sensors.c (float build)
TOOL_SRCS_sensorcmp := tools/sensorcmp/sensorcmp.c firmware/struct/sensors.c
TOOL_CFLAGS_sensorcmp := -Ifirmware
TOOL_LDLIBS_sensorcmp := -lm
$(TOOL_DIR)/sensorcmp: firmware/struct/sensors.h firmware/struct/rotor_config.h
