# pera_recording: a run's recorded table, its CSV form and atomic file writing. Plain data with
# no simulation behind it, so that the renderer plugin can read a run without pera_app (and
# Bullet) in it. Position-independent: it is linked into that plugin.
add_library(pera_recording
  src/atomic_file.cpp
  src/recorded_table.cpp
  src/trajectory_csv.cpp
)
target_include_directories(pera_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_recording PRIVATE pera_warnings)
set_target_properties(pera_recording PROPERTIES POSITION_INDEPENDENT_CODE ON)
