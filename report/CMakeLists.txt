# hp_report: SVG plots, the three-view drawing and the HTML pages; files through hp_io.
add_library(hp_report
  channels.cpp
  forces_page.cpp
  kc_page.cpp
  html.cpp
  run_report.cpp
  simulation_page.cpp
  svg.cpp
  views.cpp
  view3d.cpp)
hardpoint_embed(hp_report hardpoint::report view3d.js vendor/three/three.min.js)
target_include_directories(hp_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hp_report PUBLIC fmt::fmt hp_io PRIVATE hp_kinematics nlohmann_json::nlohmann_json)
