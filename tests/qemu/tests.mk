# Integration tests: the firmware under qemu-system-arm in -icount mode,
# once per board in TEST_BOARDS (RTROTOR_BOARD, RTROTOR_ELF).
BOARD_TEST_SCRIPTS += tests/qemu/test_tick_rate.sh tests/qemu/test_fault.sh tests/qemu/test_deterministic.sh \
                tests/qemu/test_fw_vs_reference.sh
# tools/qemu_run.sh itself: its output pipe closes with the run (make run | tee),
# and make run's load line (emulator figure beside the cycle-model estimate).
BOARD_TEST_SCRIPTS += tests/qemu/test_run_pipe.sh tests/qemu/test_run_load.sh
