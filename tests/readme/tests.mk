# README.md's commands, run as written (issue 14, feature 6): the shell
# blocks, the command table, the HIL recipe with rotorctl, the console table.
TEST_SCRIPTS += tests/readme/test_readme.sh
