# hp_studio: the design studio (docs/studio.md): the session (a design, its sweeps and study)
# and its loopback web server (cpp-httplib, Debian libcpp-httplib-dev: a compiled library whose
# pkg-config flags its header must be read with).
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(hp_studio session.cpp server.cpp)
hardpoint_embed(hp_studio hardpoint::studio studio.html studio.js studio.css)
target_include_directories(hp_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_studio PUBLIC hp_io hp_study hp_report nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::httplib fmt::fmt Threads::Threads)
