# OpenCV only writes and reads image files here (imgcodecs); all drawing is the module's own.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
shm_add_module(deck
  SOURCES image.cpp paint.cpp camera.cpp deck_model.cpp crack.cpp false_crack.cpp ground_truth.cpp
          surface.cpp vehicle.cpp renderer.cpp coverage.cpp crack_map.cpp misses.cpp
  PUBLIC_DEPS shm::core shm::config shm::geo
  PRIVATE_DEPS opencv_core opencv_imgcodecs opencv_imgproc)
