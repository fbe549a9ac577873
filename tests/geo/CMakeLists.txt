shm_add_test(test_geo SOURCES test_geo_reference.cpp DEPS shm::geo)
