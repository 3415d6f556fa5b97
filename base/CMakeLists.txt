# hp_base: the error vocabulary every library throws and the one check of a number read from
# outside (header-only; fmt for the messages).
add_library(hp_base INTERFACE)
target_include_directories(hp_base INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hp_base INTERFACE fmt::fmt)
