# Cases of sulcus-morph: NAME.prm describes the command line (see
# ../run_morph_case.sh), NAME.output is what it must print. Small input
# surfaces are in input/.
set(TEST_TARGET sulcus_morph_test_case)
deal_ii_pickup_tests()
