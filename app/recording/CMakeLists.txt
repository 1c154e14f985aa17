# pera_recording: a run's trajectory.csv read back into a recorded table. Plain data with no
# simulation behind it. Position-independent, like the table it fills.
add_library(pera_recording
  src/trajectory_csv.cpp
)
target_include_directories(pera_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_recording PUBLIC pera_recorded_table PRIVATE pera_warnings)
set_target_properties(pera_recording PROPERTIES POSITION_INDEPENDENT_CODE ON)
