# Header-only genetic algorithm library: std, Threads and the error vocabulary (base/) only.
add_library(hp_genetic INTERFACE)
target_include_directories(hp_genetic INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hp_genetic INTERFACE hp_base Threads::Threads)
