# Runs of more than one stage (see ../CMakeLists.txt and doc/architecture.md,
# "Stages").
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
