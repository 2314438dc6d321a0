# The Python module `rmdf` (pybind11): the extension rmdf._rmdf and the package rmdf/ that wraps
# it (dicts in and out, numpy arrays from sample(), exceptions with the field and the exit code).
# In the build tree the package is build/python/rmdf (PYTHONPATH=build/python); installed, it goes
# to RMDF_PYTHON_INSTALL_DIR (default lib/python3.X/dist-packages under the prefix: with the
# prefix /usr/local, a directory on Debian's python3 and Blender's sys.path).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)   # Debian's: it has python3-numpy and python3-pytest
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)   # Debian pybind11-dev
pybind11_add_module(_rmdf module.cpp)
target_link_libraries(_rmdf PRIVATE rmdf::api)
set(RMDF_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/rmdf)
set_target_properties(_rmdf PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RMDF_PYTHON_PACKAGE})
configure_file(rmdf/__init__.py ${RMDF_PYTHON_PACKAGE}/__init__.py COPYONLY)
set(RMDF_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING "where the Python package rmdf is installed (under the prefix)")
install(TARGETS _rmdf LIBRARY DESTINATION ${RMDF_PYTHON_INSTALL_DIR}/rmdf)
install(FILES rmdf/__init__.py DESTINATION ${RMDF_PYTHON_INSTALL_DIR}/rmdf)
set(RMDF_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(RMDF_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
