# tools/sweep (issue 16, item 5): the 4/rev reduction against known signals
# and host_sim's own revolution means, a 2 x 2 trimmed sweep (table, plots,
# resume, a point over --sshlogin), bad grids refused.
TEST_SCRIPTS += tests/sweep/test_reduce.sh tests/sweep/test_sweep.sh tests/sweep/test_sweep_refused.sh
