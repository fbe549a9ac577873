#pragma once
// Where an episode's traffic comes from. The env asks a factory for a source on every reset, so
// the same seed replays the same traffic (NoTraffic, scripted sources, a fresh SUMO run) and the
// env never knows which backend it drives. Every source lives in traffic/ (recorded and
// continuing traffic included); this is the env's name for the factory.

#include "traffic/traffic_source.hpp"

namespace shm::env {

/// A new traffic source for an episode, at its time 0; `seed` is derived from the episode seed.
using TrafficFactory = traffic::TrafficFactory;

}  // namespace shm::env
