# The Python package `pera` (docs/python.md): pera/__init__.py (the Python part: the sweep's
# table, re-exports), pera/__init__.pyi (the type stubs) and the pybind11 extension pera._pera over
# pera_io (and the scenario), for the system Python 3 (the top-level CMakeLists.txt points
# FindPython3 at /usr/bin/python3). The target is pera_python (`pera` is the command's); the file
# is pera/_pera.cpython-3XX-<arch>.so. The build folder python/ is importable as it is
# (PYTHONPATH=build/python); setup.py at the root builds this target for `pip install .`.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (the simulation is in the static libraries, compiled
# without it; LTO here only made a slower link with lto-wrapper warnings) and no strip.
pybind11_add_module(pera_python NO_EXTRAS
  src/module.cpp
  src/scenario_binding.cpp
  src/controller_binding.cpp
  src/sweep_binding.cpp
  src/signal_poll.cpp
  src/python_overrides.cpp
  src/summary_to_python.cpp
)
set(PERA_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/pera)
set_target_properties(pera_python PROPERTIES OUTPUT_NAME _pera
  LIBRARY_OUTPUT_DIRECTORY ${PERA_PYTHON_PACKAGE_DIR})
target_include_directories(pera_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(pera_python PRIVATE PERA_VERSION="${PROJECT_VERSION}")
target_link_libraries(pera_python PRIVATE pera_io pera_warnings)
# The static libraries' symbols stay inside the module (hidden): calls between them bind
# directly instead of through the PLT, and they cannot clash with another module's.
target_link_options(pera_python PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python files beside the extension, so that the build folder imports as the
# installed package does (copied again when they change).
set(PERA_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f ${PERA_PYTHON_FILES})
  configure_file(pera/${f} ${PERA_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

# The static libraries the module links go into a shared object: position-independent code.
# The model, controller, urdf and plant components and pera_recorded_table have it already
# (cmake/pera_install.cmake, sim/).
set_target_properties(pera_sim pera_scenario pera_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed next to the command's data: PYTHONPATH=<prefix>/lib/python3/dist-packages (the
# folder Debian's python3 reads for /usr). The module finds <prefix>/share/pera from its own
# location (common/src/resource_paths.cpp).
set(PERA_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(TARGETS pera_python LIBRARY DESTINATION ${PERA_PYTHON_INSTALL_DIR}/pera)
list(TRANSFORM PERA_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/pera/)
install(FILES ${PERA_PYTHON_FILES} DESTINATION ${PERA_PYTHON_INSTALL_DIR}/pera)

if(PERA_BUILD_TESTS)
  # pytest on the module of this build; nothing written into the source tree (no .pytest_cache,
  # no __pycache__). PERA_EXE: the command the tests compare with.
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PERA_EXE=$<TARGET_FILE:pera>;PERA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 900)
  # `pip install .` into a fresh venv and the library API's tests on what it installed
  # (docs/python.md); the extension is this build's target, so pip's build is a no-op here.
  add_test(NAME python_venv_install
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/venv_install_test.sh ${Python3_EXECUTABLE}
            ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(python_venv_install PROPERTIES TIMEOUT 900)
endif()
