# detect/ is the only user of OpenCV's feature code (imgproc, and dnn for the CNN's inference); it
# stays out of the public headers.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)
shm_add_module(detect
  SOURCES cv_view.cpp detector.cpp canny.cpp matching.cpp synthetic.cpp concrete_texture.cpp dataset.cpp evaluate.cpp sim_frames.cpp
          cnn.cpp dnn_forward.cpp measure.cpp train_cnn.cpp photo_patches.cpp
  PUBLIC_DEPS shm::core shm::config shm::deck shm::nn
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_dnn)
# The shipped weights live in the source tree (models/crack_cnn.shmnn).
target_compile_definitions(shm_detect PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
