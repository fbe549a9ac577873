shm_add_test(test_deck
  SOURCES test_image.cpp test_paint.cpp test_camera.cpp test_deck_model.cpp test_crack.cpp test_false_crack.cpp
          test_ground_truth.cpp test_surface.cpp test_vehicle.cpp test_renderer.cpp test_coverage.cpp
          test_crack_map.cpp test_misses.cpp
  DEPS shm::deck)
