shm_add_test(test_rl
  SOURCES test_conformance.cpp test_seeds.cpp test_gae.cpp test_buffer.cpp test_categorical.cpp
          test_actor_critic.cpp test_policy.cpp test_ppo_loss.cpp test_ppo.cpp test_collector.cpp test_evaluate.cpp
          test_policy_file.cpp test_training_log.cpp test_data_parallel.cpp test_trainer.cpp test_ppo_config.cpp test_env_mix.cpp
  DEPS shm::rl)
