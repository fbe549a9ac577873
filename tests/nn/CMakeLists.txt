shm_add_test(test_nn
  SOURCES test_init.cpp test_dense.cpp test_conv2d.cpp test_pool.cpp test_activation.cpp test_loss.cpp
          test_sequential.cpp test_adam.cpp test_param_file.cpp test_models.cpp test_train.cpp test_scratch.cpp
  DEPS shm::nn)
