add_library(tandem_dynamics state_space.cpp modes.cpp zeros.cpp response.cpp
  stability_conditions.cpp dynamics_component.cpp)
target_link_libraries(tandem_dynamics PUBLIC tandem_core Eigen3::Eigen)
tandem_add_test(dynamics
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_dynamics.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_dynamics_conditions.cpp
  LIBS tandem_dynamics)
