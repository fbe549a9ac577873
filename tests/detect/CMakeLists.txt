shm_add_test(test_detect
  SOURCES test_canny.cpp test_matching.cpp test_synthetic.cpp test_concrete_texture.cpp test_dataset.cpp test_evaluate.cpp test_cnn.cpp test_train_cnn.cpp test_sim_frames.cpp test_photo_patches.cpp test_measure.cpp
  DEPS shm::detect)
