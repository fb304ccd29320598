# Checkpoint/restart cases of sulcus (see ../CMakeLists.txt and the
# "restart" key of ../run_case.sh).
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
