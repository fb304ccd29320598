# sulcus cases of the mesh import (small self-made files in input/): each
# reader, each refusal, the tet-to-hex split.
set(TEST_TARGET sulcus_test_case)
deal_ii_pickup_tests()
