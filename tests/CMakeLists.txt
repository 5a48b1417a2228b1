include(CalligraphyTesting)

add_subdirectory(strokes)
add_subdirectory(nn)
add_subdirectory(e2e)
if(CALLIGRAPHY_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(benchmarks)
