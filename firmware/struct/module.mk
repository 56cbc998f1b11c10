# Shared data layouts (the modal ROM table, the rotor configuration, the
# sensor record and its catalog).
FW_SRCS += firmware/struct/sensors.c
UNIT_TESTS += tests/firmware/struct/test_modal_table.c tests/firmware/struct/test_sensor_catalog.c
# CSV headers in name_unit form, from host_sim and sensorcmp decode
TEST_SCRIPTS += tests/firmware/struct/test_csv_units.sh
