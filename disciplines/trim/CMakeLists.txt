add_library(tandem_trim drag_polar.cpp cruise_trim.cpp trim_component.cpp)
target_link_libraries(tandem_trim PUBLIC tandem_core tandem_aero)
tandem_add_test(trim SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_trim.cpp LIBS tandem_trim)
