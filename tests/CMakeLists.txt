tandem_add_test(fixed_point SOURCES core/test_fixed_point.cpp LIBS tandem_core)
tandem_add_test(config SOURCES core/test_config.cpp LIBS tandem_core)
tandem_add_test(cli SOURCES app/test_cli.cpp LIBS tandem_core)
tandem_add_test(wigeon_convergence SOURCES integration/test_wigeon_convergence.cpp LIBS tandem_disciplines)
