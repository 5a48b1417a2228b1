# SPDX-License-Identifier: Apache-2.0
# The 3D renderer (engine/render), headless through OSMesa: no display needed. Labelled unit
# (so the ASan job runs them too) and gl.
calligraphy_add_test(NAME gl_functions_test LABELS unit gl SOURCES gl_functions_test.cpp
  LIBS calligraphy_engine)
calligraphy_add_test(NAME scene_layout_test LABELS unit SOURCES scene_layout_test.cpp
  LIBS calligraphy_engine)
calligraphy_add_test(NAME render_golden_test LABELS unit gl SOURCES render_golden_test.cpp
  LIBS calligraphy_engine)
# Under ASan, Mesa's own small leak per OSMesa context is suppressed for every test by the
# `asan` test preset (tests/support/third_party_leaks.supp).
