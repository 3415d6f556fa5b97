# The design studio end to end, in one program: the server's API against the CLI, its
# refusals, the page in headless Chromium (tests/studio/studio_check.py); screenshots and
# scratch files in <build>/studio-check.
# Debian's interpreter, which python3-websocket installs into, unless one was named.
if(Python_EXECUTABLE)
  set(studio_python ${Python_EXECUTABLE})
else()
  set(studio_python /usr/bin/python3)
endif()
add_test(NAME studio_browser
         COMMAND ${studio_python} ${CMAKE_CURRENT_SOURCE_DIR}/studio_check.py $<TARGET_FILE:hardpoint>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/studio-check)
set_tests_properties(studio_browser PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
hardpoint_test_scratch(studio_browser)
