# sulcus-morph on the real brain surfaces of SULCUS_DATA_DIR (never copied
# into the repository); same runner as tests/morph.
set(TEST_TARGET sulcus_morph_test_case)
deal_ii_pickup_tests()
