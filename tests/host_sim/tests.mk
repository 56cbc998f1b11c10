# host_sim: command line (test_cli.sh), the --tcp server (test_tcp_server.sh),
# --realtime's stop on SIGINT/SIGTERM and its timing summary
# (test_realtime_stop.sh).
TEST_SCRIPTS += tests/host_sim/test_cli.sh tests/host_sim/test_tcp_server.sh \
                tests/host_sim/test_realtime_stop.sh
