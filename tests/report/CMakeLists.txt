hardpoint_add_test(report_tests svg_test.cpp run_report_test.cpp simulation_page_test.cpp view3d_test.cpp)
target_link_libraries(report_tests PRIVATE hp_report)

# The browser check: the fixture pages and the forces and K&C pages opened in headless
# Chromium; screenshots land in <build>/report-screenshots.
add_executable(report_fixture_pages fixture_pages.cpp)
target_link_libraries(report_fixture_pages PRIVATE hp_report)
add_test(NAME report_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.sh $<TARGET_FILE:report_fixture_pages>
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/run ${PROJECT_BINARY_DIR}/report-screenshots
                 $<TARGET_FILE:hardpoint> ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)

# The 3-D view of a simulate --plot page in headless Chromium (screenshots in
# <build>/view3d-check).
add_test(NAME report_view3d
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view3d_check.sh $<TARGET_FILE:hardpoint> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/view3d-check)
set_tests_properties(report_view3d PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)
hardpoint_test_scratch(report_browser report_view3d)
