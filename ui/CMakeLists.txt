set(CMAKE_AUTOMOC ON)
add_library(calligraphy_ui STATIC
  studio_app.cpp
)
calligraphy_target(calligraphy_ui)
target_include_directories(calligraphy_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_ui PUBLIC calligraphy_engine Qt5::Widgets)
