calligraphy_add_test(NAME statistics_test LABELS unit SOURCES statistics_test.cpp LIBS calligraphy_engine)
