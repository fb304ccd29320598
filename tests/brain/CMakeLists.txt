# sulcus on the real brain surfaces of SULCUS_DATA_DIR (never copied into
# the repository): import, mesh and grow, as the shipped brain scenes do.
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
