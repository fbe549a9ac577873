shm_add_test(test_experiment SOURCES test_sweep.cpp test_traffic_run.cpp test_inspection_run.cpp test_plot.cpp test_run_sweep.cpp
          test_training_run.cpp test_settings.cpp test_traffic_mix.cpp test_env_factory.cpp
          test_report.cpp test_claims.cpp test_results_report.cpp test_twin_campaign.cpp test_twin_report.cpp test_paired.cpp
          test_run_spec.cpp
  DEPS shm::experiment shm::deck)

# The live sumo-gui view under a virtual X display; skipped (77) only where xvfb-run is missing.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(test_gui_view test_gui_view.cpp)
target_link_libraries(test_gui_view PRIVATE shm::experiment shm::env shm::deck shm_catch_main ${OpenCV_LIBS})
target_compile_definitions(test_gui_view PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shm_set_warnings(test_gui_view)
add_test(NAME test_gui_view
         COMMAND sh -c "command -v xvfb-run >/dev/null || exit 77; exec xvfb-run -a -s '-screen 0 1280x1024x24' \"$0\"" $<TARGET_FILE:test_gui_view>)
set_tests_properties(test_gui_view PROPERTIES SKIP_RETURN_CODE 77 LABELS gui ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
