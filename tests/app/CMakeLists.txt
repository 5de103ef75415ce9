jamscope_add_test(test_cli test_cli.cpp)
add_dependencies(test_cli jamscope-cli)
jamscope_add_test(test_strain_cli test_strain_cli.cpp)
add_dependencies(test_strain_cli jamscope-cli)
