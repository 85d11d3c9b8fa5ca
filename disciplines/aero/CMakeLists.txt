add_library(tandem_aero atmosphere.cpp planform.cpp lift_slope.cpp downwash.cpp drag.cpp
  pitching_moment.cpp profile_drag.cpp tandem_polar.cpp)
target_include_directories(tandem_aero PUBLIC ${PROJECT_SOURCE_DIR})
tandem_add_test(aero SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_aero.cpp LIBS tandem_aero)
