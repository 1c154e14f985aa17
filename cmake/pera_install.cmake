# Install rules: headers, the libraries and their CMake package (find_package(pera CONFIG)), the
# pera command with its data. Included from the top-level CMakeLists.txt after the targets exist.
#
# Layout under the prefix (resource_paths.cpp finds the data relative to bin/pera):
#   bin/pera
#   include/pera/{common,model,urdf,planning,control,analysis,plant,sim,scenario,io}/
#   lib/libpera_*.a, lib/cmake/pera/
#   share/pera/assets/pera/   the PERA's URDF and meshes
#   share/pera/tools/plot_run.py, plot_sweep.py, plot_tune.py, plot_compare.py (and
#   figure_file.py, which they import), slurm_sweep.sh, parallel_sweep.sh
#   share/pera/configs/       the example scenarios
#
# The libraries are static with position-independent code (BUILD_SHARED_LIBS=ON gives shared
# ones, untested): the installed pera and a consumer's controller are self-contained binaries
# with no run-time search path to get right when the prefix moves, and PIC lets the libraries
# still go into a shared object (a plugin), at no measured cost (docs/install.md). The price is
# that a static library's private dependencies are link dependencies of whoever links it:
# peraConfig.cmake finds them, per component, only for the components asked for.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PERA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pera)

# One export set per component, so that a consumer loads (and finds the dependencies of) only
# the components it asks for. sim, scenario and io are the bench's own layers (the closed loop,
# the scenario and its Setup, the run folders: docs/cpp_api.md); each export set also holds the
# helper libraries its component links that no earlier component has (_pera_helpers_<c>).
set(_pera_components common model planning control analysis urdf urdf_meshes plant sim scenario
    io)
set(_pera_helpers_sim pera_recorded_table)
set(_pera_helpers_scenario pera_common_files pera_picture_settings)
foreach(component IN LISTS _pera_components)
  set(_pera_targets pera_${component} ${_pera_helpers_${component}})
  foreach(target IN LISTS _pera_targets)
    string(REGEX REPLACE "^pera_" "" _pera_export_name ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${_pera_export_name})
    get_target_property(_pera_type ${target} TYPE)
    # pera_common is headers only (nothing compiled); -DCMAKE_POSITION_INDEPENDENT_CODE=OFF: none.
    if(_pera_type STREQUAL "INTERFACE_LIBRARY")
    elseif(NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      # PIC code by default lets a shared object's global functions be replaced at load time
      # (interposed), which costs GCC inlining and direct calls; a static library's never are.
      if(NOT BUILD_SHARED_LIBS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -fno-semantic-interposition)
      endif()
    endif()
  endforeach()
  install(TARGETS ${_pera_targets} EXPORT pera_${component}_targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION bin)
  install(EXPORT pera_${component}_targets
    NAMESPACE pera::
    FILE pera_${component}_targets.cmake
    DESTINATION ${PERA_INSTALL_CMAKEDIR})
endforeach()

# pera_urdf_meshes has no headers of its own: robot_meshes.hpp sits with the URDF reader's.
# Every installed header includes installed headers only (install_test.sh checks): the loader's
# private ones stay in scenario/src.
foreach(dir common/include model/include model/urdf/include planning/include control/include
            analysis/include plant/include sim/include scenario/include io/include)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/peraConfig.cmake.in
  ${PROJECT_BINARY_DIR}/peraConfig.cmake
  INSTALL_DESTINATION ${PERA_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/peraConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/peraConfig.cmake ${PROJECT_BINARY_DIR}/peraConfigVersion.cmake
  DESTINATION ${PERA_INSTALL_CMAKEDIR})

# The command and its data. bin/ and share/pera/ are fixed (not GNUInstallDirs' BINDIR and
# DATADIR): resource_paths.cpp looks for ../share/pera next to the binary.
install(TARGETS pera RUNTIME DESTINATION bin)
# The renderer module, loaded by pera with dlopen from <bin>/../lib/pera/ when pictures are asked.
install(TARGETS pera_render_plugin LIBRARY DESTINATION lib/pera)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/pera DESTINATION share/pera/assets)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_run.py ${PROJECT_SOURCE_DIR}/tools/plot_sweep.py
  ${PROJECT_SOURCE_DIR}/tools/plot_tune.py ${PROJECT_SOURCE_DIR}/tools/plot_compare.py
  ${PROJECT_SOURCE_DIR}/tools/figure_file.py
  ${PROJECT_SOURCE_DIR}/tools/slurm_sweep.sh ${PROJECT_SOURCE_DIR}/tools/parallel_sweep.sh
  DESTINATION share/pera/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION share/pera/configs
  FILES_MATCHING PATTERN "*.yaml")
