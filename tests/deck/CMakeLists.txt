shm_add_test(test_deck
  SOURCES test_camera.cpp test_deck_model.cpp test_crack.cpp
  DEPS shm::deck)
