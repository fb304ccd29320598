# A short, deterministic run of sulcus-fuzz (benchmarks/fuzz): mutated
# copies of the test inputs for every reader; described like a morph/ case.
set(TEST_TARGET sulcus_fuzz_test_case)
deal_ii_pickup_tests()
