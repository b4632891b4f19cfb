# python: the `hbird` Python module (pybind11, numpy arrays), built against
# Debian's /usr/bin/python3 (HBIRD_PYTHON_EXECUTABLE). Lands in
# build/python/; PYTHONPATH=build/python python3 -c 'import hbird'.
pybind11_add_module(hbird_python MODULE
  hbird_module.cc
  python_law.cc
)
set_target_properties(hbird_python PROPERTIES OUTPUT_NAME hbird
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(hbird_python PRIVATE hbird_trial)
target_compile_options(hbird_python PRIVATE ${HBIRD_WARNINGS})
# Where the interpreter looks: Debian's python3 searches
# /usr/lib/python3/dist-packages for the system prefix and
# PREFIX/lib/python3.X/dist-packages for /usr/local (and any other prefix).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(hbird_python_site lib/python3/dist-packages)
else()
  set(hbird_python_site
      lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(HBIRD_PYTHON_INSTALL_DIR ${hbird_python_site} CACHE PATH
    "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS hbird_python
        LIBRARY DESTINATION ${HBIRD_PYTHON_INSTALL_DIR})
install(FILES hbird.pyi DESTINATION ${HBIRD_PYTHON_INSTALL_DIR} OPTIONAL)
