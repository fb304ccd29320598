# Unit checks compiled against the library (see ../CMakeLists.txt).
set(TEST_LIBRARIES sulcus_lib)
deal_ii_pickup_tests()
