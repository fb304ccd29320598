# Parameter-file cases of sulcus (see ../CMakeLists.txt).
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
