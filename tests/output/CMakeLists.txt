# Cases of the solution files of sulcus (see ../CMakeLists.txt and the
# "files" key of ../run_case.sh).
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
