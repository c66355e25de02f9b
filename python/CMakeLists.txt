# The `tdbn` Python module (pybind11 over tdbn::lab; docs/python.md), installed into
# TDBN_PYTHON_INSTALL_DIR beside the rest of the install.
pybind11_add_module(tdbn_python tdbn_module.cpp)
set_target_properties(tdbn_python PROPERTIES OUTPUT_NAME tdbn)
target_link_libraries(tdbn_python PRIVATE tdbn::lab)
set(TDBN_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Install folder of the Python module, relative to the prefix (Debian's layout)")
install(TARGETS tdbn_python LIBRARY DESTINATION ${TDBN_PYTHON_INSTALL_DIR})
