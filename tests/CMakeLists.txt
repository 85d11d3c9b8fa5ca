tandem_add_test(fixed_point SOURCES core/test_fixed_point.cpp LIBS tandem_core)
