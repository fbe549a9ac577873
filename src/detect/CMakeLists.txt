# detect/ is the only user of OpenCV's feature code (imgproc); it stays out of the public headers.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
shm_add_module(detect
  SOURCES cv_view.cpp detector.cpp canny.cpp matching.cpp synthetic.cpp dataset.cpp evaluate.cpp
  PUBLIC_DEPS shm::core shm::config shm::deck
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
