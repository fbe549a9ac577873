# Net metres to WGS84 longitude/latitude for maps; the only user of PROJ, kept private.
find_package(PROJ REQUIRED CONFIG)
shm_add_module(geo
  SOURCES geo_reference.cpp
  PUBLIC_DEPS shm::core shm::config
  PRIVATE_DEPS PROJ::proj)
