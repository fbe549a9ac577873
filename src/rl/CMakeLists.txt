shm_add_module(rl
  SOURCES ppo_config.cpp conformance.cpp gae.cpp buffer.cpp categorical.cpp actor_critic.cpp ppo_loss.cpp ppo.cpp policy.cpp
          evaluate.cpp collector.cpp policy_file.cpp training_log.cpp data_parallel.cpp
          trainer.cpp env_mix.cpp
  PUBLIC_DEPS shm::nn Eigen3::Eigen)
