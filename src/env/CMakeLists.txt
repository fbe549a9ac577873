# The inspection MDP: rules, observation, the env over deck + detector + a traffic source
# (interface only: SUMO stays inside traffic/), metrics, bridge-aware policies and episodes.
shm_add_module(env
  SOURCES action.cpp rules.cpp observation.cpp detection_log.cpp metrics.cpp vehicles.cpp
          inspection_env.cpp lawnmower.cpp greedy.cpp oracle.cpp run_episode.cpp
  PUBLIC_DEPS shm::core shm::config shm::traffic shm::deck shm::detect shm::rl)
