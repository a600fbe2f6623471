set(TEST_LIBRARIES spatula_core)
set(TEST_TARGET spatula)
deal_ii_pickup_tests()
